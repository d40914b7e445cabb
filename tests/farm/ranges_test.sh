#!/usr/bin/env bash
# Farm runs without a farm: for each scene, every job of `inbetween plan`
# (--interval K) and a few --frames ranges, each in its own process, give
# the same bytes as the same files of one whole run; per-job metrics,
# gathered in job order under one header, equal the whole run's report.
#   tests/farm/ranges_test.sh INBETWEEN SCENE...
set -euo pipefail
inbetween=$(realpath "$1")
shift
work=$(mktemp -d /tmp/inbetween_ranges.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "ranges_test: $*"; exit 1; }
for scene in "$@"; do
  [ -e "$scene" ] || { echo "ranges_test: $scene absent, skipped"; continue; }
  name=$(basename "$(dirname "$scene")")_$(basename "$scene")
  out="$work/$name"
  "$inbetween" "$scene" -q -o "$out/whole" --metrics "$out/whole.csv"
  "$inbetween" plan "$scene" -q > "$out.plan"
  jobs=0
  while IFS=$'\t' read -r k frames; do
    "$inbetween" "$scene" -q -j 1 --interval "$k" -o "$out/jobs" --metrics "$out/metrics_$k.csv"
    jobs=$((jobs + 1))
  done < "$out.plan"
  { head -1 "$out/metrics_0.csv"; for k in $(seq 0 $((jobs - 1))); do tail -n +2 "$out/metrics_$k.csv"; done; } > "$out/gathered.csv"
  diff -r "$out/whole" "$out/jobs" >/dev/null || fail "$scene: --interval jobs differ from the whole run: $(diff -rq "$out/whole" "$out/jobs" | head -3)"
  cmp -s "$out/whole.csv" "$out/gathered.csv" || fail "$scene: gathered metrics differ from the whole run's"
  # Ranges that start and end inside intervals, at keys, and run to the end.
  last=$(tail -1 "$out.plan" | cut -f2 | cut -d- -f2)
  for range in "$((last / 3))-$((2 * last / 3))" "$((last / 2))" "$((last - 2))-"; do
    "$inbetween" "$scene" -q --frames "$range" -o "$out/range_$range"
    for f in "$out/range_$range"/*; do
      cmp -s "$f" "$out/whole/$(basename "$f")" || fail "$scene: --frames $range: $(basename "$f") differs"
    done
    [ -n "$(ls "$out/range_$range")" ] || fail "$scene: --frames $range wrote nothing"
  done
  echo "ranges_test: $scene: $jobs jobs and 3 ranges equal to the whole run"
done
