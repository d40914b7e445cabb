#!/usr/bin/env bash
# The unit tests, the bad-input corpus and the fuzz corpora's replays under AddressSanitizer and
# UndefinedBehaviorSanitizer (g++'s), in build-asan/. Any report fails.
# Leak checking is on everywhere except the GL and render tests: Mesa's
# drivers (dlopened, then unloaded) and OpenImageIO's plugins leave a few
# allocations that LeakSanitizer can only attribute to "<unknown module>",
# so no suppression file can name them; those tests still run under ASan and
# UBSan with detect_leaks=0.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build-asan
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" >/dev/null
cmake --build "$build" -j "$(nproc)" --target inbetween inbetween_tests fuzz_replays >/dev/null
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=1 "$build/tests/inbetween_tests" "~[gl]~[render]"
ASAN_OPTIONS=detect_leaks=0 "$build/tests/inbetween_tests" "[gl],[render]"
ASAN_OPTIONS=detect_leaks=1 python3 tests/data/bad/run_corpus.py "$build/inbetween"
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir "$build" -R fuzz_replay --output-on-failure
echo "sanitizers: no report"
