#!/usr/bin/env bash
# Builds the libFuzzer targets with Debian's clang (ASan + UBSan) in
# build-fuzz/ and runs each for SECONDS (default 30) on its seed corpus in
# tests/fuzz/corpus/TARGET, growing a working corpus in build-fuzz/corpus.
# A finding stops the run with a non-zero status and leaves the input as
# build-fuzz/crash-*; commit it under tests/fuzz/regressions/TARGET/ once
# fixed. Regression inputs are replayed first, every run.
#   tests/fuzz/run.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(drawing_json scene lattice_json svg svg_path frite scap register scene_folder)
build=build-fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DINBETWEEN_FUZZ=ON \
  -DINBETWEEN_WITH_GL=OFF -DINBETWEEN_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/fuzz_$t"
  regressions=tests/fuzz/regressions/$t
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$bin" -runs=0 "$regressions"/* >"$build/fuzz_${t}_regressions.log" 2>&1 ||
      { tail -40 "$build/fuzz_${t}_regressions.log"; exit 1; }
    echo "fuzz_$t: $(ls "$regressions" | wc -l) regression inputs pass"
  fi
  work="$build/corpus/$t"
  mkdir -p "$work"
  echo "fuzz_$t: ${seconds} s"
  "$bin" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
    -artifact_prefix="$build/" -print_final_stats=1 "$work" "tests/fuzz/corpus/$t" 2>"$build/fuzz_$t.log" ||
    { tail -40 "$build/fuzz_$t.log"; exit 1; }
  grep -E "cov: " "$build/fuzz_$t.log" | tail -1
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" "$build/fuzz_$t.log"
done
echo "fuzz: no finding"
