#!/usr/bin/env bash
# Faults a render farm meets (docs/farm.md, "Faults"): every job of a shot
# writing one folder at once; a job killed mid-run and run again; a rerun
# with other options over an old run's frames. Each must leave a complete,
# consistent set of frames (byte-identical to one clean run) and no
# temporaries. The full disk is tests/farm/full_disk_test.sh.
#   tests/farm/faults_test.sh INBETWEEN KEY1 KEY2 LARGE_SCENE
set -uo pipefail
bin=$(realpath "$1")
k1=$(realpath "$2")
k2=$(realpath "$3")
large=$(realpath "$4")
work=$(mktemp -d /tmp/inbetween_faults.XXXXXX)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/../checks.sh"
same_tree() { diff -r "$1" "$2" >/dev/null; }
no_temporaries() { test -z "$(find "$1" -name '.inbetween-*' 2>/dev/null)"; }

# A shot of four keys (three jobs), and its frames from one clean run.
shot=("$k1" "$k2" "$k1" "$k2" -n 5)
"$bin" "${shot[@]}" -q -o "$work/single" || exit 1
jobs=$("$bin" plan "${shot[@]}" | wc -l)
check "the shot has three jobs" test "$jobs" -eq 3

# 1. Every job at once, one folder.
for round in 1 2 3; do
  for k in $(seq 0 $((jobs - 1))); do
    "$bin" "${shot[@]}" --interval "$k" -j 1 -q -o "$work/concurrent" &
  done
  wait
  check "concurrent jobs, round $round: the whole run's frames" same_tree "$work/single" "$work/concurrent"
  check "concurrent jobs, round $round: no temporaries" no_temporaries "$work/concurrent"
done

# 2. A job killed mid-run (SIGKILL: no cleanup of its own), then run again.
"$bin" "$large" -q -o "$work/large_single" --interval 0 -j 1 || exit 1
killed=0
for attempt in 1 2 3 4 5; do
  rm -rf "$work/killed"
  "$bin" "$large" -q -o "$work/killed" --interval 0 -j 1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ -z "$(find "$work/killed" -name '.inbetween-*' 2>/dev/null | head -1)" ]; do
    sleep 0.002  # until its first temporary is staged
  done
  kill -STOP "$pid" 2>/dev/null  # frozen at once, then killed
  staged=$(find "$work/killed" -name '.inbetween-*' 2>/dev/null | wc -l)
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ "$staged" -gt 0 ]; then killed=1; break; fi
done
check "a job was killed while it had staged files" test "$killed" -eq 1
check "the killed job landed no frame" test -z "$(find "$work/killed" -name 'frame_*' 2>/dev/null)"
"$bin" "$large" -q -o "$work/killed" --interval 0 -j 1
check "the rerun after a kill: the job's frames" same_tree "$work/large_single" "$work/killed"
check "the rerun removed the killed run's temporaries" no_temporaries "$work/killed"

# 3. A rerun with other options over an old run's frames: no stale frame stays.
"$bin" "$k1" "$k2" -n 24 --format svg,json -q -o "$work/rerun" || exit 1
"$bin" "$k1" "$k2" -n 6 --format svg -q -o "$work/rerun" || exit 1
"$bin" "$k1" "$k2" -n 6 --format svg -q -o "$work/fresh" || exit 1
check "a rerun with fewer frames and formats: exactly its own frames" same_tree "$work/fresh" "$work/rerun"
# A job owns its range only: another job's frames in the folder stay.
"$bin" "${shot[@]}" --format svg,json -q -o "$work/partial" || exit 1
"$bin" "${shot[@]}" --interval 1 -q -o "$work/partial" || exit 1
check "a job's rerun keeps the other jobs' JSON frames" test "$(ls "$work/partial" | grep -c '\.json$')" -eq 13
check "a job's rerun removes its own stale JSON frames" test -z "$(ls "$work/partial" | grep -E 'frame_00(0[7-9]|1[0-2])\.json')"

echo "faults_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
