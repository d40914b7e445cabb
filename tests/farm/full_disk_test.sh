#!/usr/bin/env bash
# The disk fills up during a run (docs/farm.md, "Faults"): on a small tmpfs,
# a run that cannot fit exits 4 with one line naming the file, and the
# previous run's frames stay whole, with no temporary left. Exit 77 (ctest:
# skipped) with a message where a tmpfs cannot be mounted (needs root).
#   tests/farm/full_disk_test.sh INBETWEEN KEY1 KEY2
set -uo pipefail
bin=$(realpath "$1")
k1=$(realpath "$2")
k2=$(realpath "$3")
work=$(mktemp -d /tmp/inbetween_full.XXXXXX)
mkdir -p "$work/full"
cleanup() {
  umount "$work/full" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
if ! mount -t tmpfs -o size=512k tmpfs "$work/full" 2>/dev/null; then
  echo "full_disk_test: skipped: cannot mount a tmpfs here (needs root)"
  exit 77
fi
. "$(dirname "$0")/../checks.sh"
"$bin" "$k1" "$k2" -n 2 -q -o "$work/full/out" || exit 1
cp -r "$work/full/out" "$work/before"
"$bin" "$k1" "$k2" -n 24 --format svg,json -q -o "$work/full/out" 2>"$work/err"
code=$?
check "a full disk: exit 4" test "$code" -eq 4
check "a full disk: one line naming the file" bash -c "test \$(wc -l <'$work/err') -eq 1 && grep -q 'No space left' '$work/err'"
check "a full disk: the previous frames are whole" diff -r "$work/before" "$work/full/out"
check "a full disk: no temporaries" test -z "$(find "$work/full" -name '.inbetween-*')"
echo "full_disk_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
