#!/usr/bin/env bash
# The unit tests once in a Debug build (build-debug/): assertions on, and the
# floating-point trap armed around every test case outside [gl], [render] and
# [fp-unsafe] (tests/main.cpp), so a NaN, a division by zero or an overflow
# in the project's code aborts the test where it is born.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-debug -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build build-debug -j "$(nproc)" --target inbetween_tests >/dev/null
build-debug/tests/inbetween_tests
echo "debug: unit tests pass with assertions and FP traps"
