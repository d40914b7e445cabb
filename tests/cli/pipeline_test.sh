#!/usr/bin/env bash
# The conventions render pipelines rely on (docs/cli.md): frame-name
# patterns in -o, --frame-offset, oiiotool frame lists, --log json events
# and --changed-only reruns.
# Usage: pipeline_test.sh INBETWEEN SOURCE_DIR
set -u
bin=$1
src=$(cd "$2" && pwd)
k1=$src/samples/01_style/key1.json
k2=$src/samples/01_style/key2.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/../checks.sh"

# The reference: the old naming, frames 0..6.
run 0 "$k1" "$k2" -n 5 -o "$work/ref" --format svg,json -q

# Patterns: '#' and '@' a digit each, %0Nd, the extension picks the format.
run 0 "$k1" "$k2" -n 5 -o "$work/hash/frame.####.svg" -q
check "####: frame.0000.svg .. frame.0006.svg" test "$(ls "$work/hash" | tr '\n' ' ')" = \
  "frame.0000.svg frame.0001.svg frame.0002.svg frame.0003.svg frame.0004.svg frame.0005.svg frame.0006.svg "
check "####: the same bytes as frame_0003.svg" cmp -s "$work/hash/frame.0003.svg" "$work/ref/frame_0003.svg"
run 0 "$k1" "$k2" -n 5 -o "$work/at/shot_@@@.json" -q
check "@@@ with .json: JSON frames only" test "$(ls "$work/at" | tr '\n' ' ')" = \
  "shot_000.json shot_001.json shot_002.json shot_003.json shot_004.json shot_005.json shot_006.json "
check "@@@: the same bytes as frame_0002.json" cmp -s "$work/at/shot_002.json" "$work/ref/frame_0002.json"
run 0 "$k1" "$k2" -n 5 -o "$work/pf/f%03d_v2.png" --format svg,json -q
check "%03d with --format: the formats given, the pattern's name" test -f "$work/pf/f004_v2.svg" -a -f "$work/pf/f004_v2.json" \
  -a ! -e "$work/pf/f004_v2.png"
run 0 "$k1" "$k2" -n 5 -o "$work/gif/take.####" --format svg --sheet --gif 12 -q 2>/dev/null || true
if [ -f "$work/gif/take.gif" ]; then
  check "the shot's own files are named after the pattern's prefix" test -f "$work/gif/take_sheet.png"
fi
run 2 "$k1" "$k2" -o "$work/two/a##b##.svg"
check "two numbers in a pattern: refused, saying so" bash -c "grep -q 'two frame numbers' '$work/stderr'"
run 2 "$k1" "$k2" -o "$work/exr/f.####.exr"
check "a pattern of another format: refused" bash -c "grep -q 'not .exr' '$work/stderr'"
run 2 "$k1" "$k2" -o "$work/nm/f.####.svg" --name other
check "refused patterns write nothing" test ! -e "$work/two" -a ! -e "$work/exr" -a ! -e "$work/nm"

# A rerun with the pattern over an older run of more frames leaves no stale frame.
run 0 "$k1" "$k2" -n 2 -o "$work/hash/frame.####.svg" -q
check "rerun with fewer frames: stale pattern frames removed" test "$(ls "$work/hash" | wc -l)" -eq 4

# --frame-offset: VFX numbering from 1001; --frames counts in it.
run 0 "$k1" "$k2" -n 5 -o "$work/vfx/shot.####.svg" --frame-offset 1001 -q
check "offset 1001: frames 1001..1007" test "$(ls "$work/vfx" | head -1)" = "shot.1001.svg" -a \
  "$(ls "$work/vfx" | tail -1)" = "shot.1007.svg"
check "offset: the same drawing" bash -c "diff <(grep -v 'data-frame' '$work/vfx/shot.1004.svg') <(grep -v 'data-frame' '$work/ref/frame_0003.svg')"
run 0 plan "$k1" "$k2" -n 5 --frame-offset 1001
check "plan numbers the jobs' frames from the offset" test "$out" = "$(printf '0\t1001-1007')"

# Frame lists: ranges, steps and single frames, as oiiotool reads them.
run 0 "$k1" "$k2" -n 5 -o "$work/list/f.####.svg" --frame-offset 1001 --frames 1001-1002,1004-1007x2
check "list: 1001, 1002, 1004, 1006" test "$(ls "$work/list" | tr '\n' ' ')" = "f.1001.svg f.1002.svg f.1004.svg f.1006.svg "
check "list: the review counts the list's inbetweens" test "$err" = "inbetween: 0 of 3 frames need review"
check "list frames are the whole run's" cmp -s "$work/list/f.1006.svg" "$work/vfx/shot.1006.svg"
run 2 "$k1" "$k2" --frames 1-3,2-4
check "overlapping list: refused" bash -c "grep -q 'overlap' '$work/stderr'"
run 2 "$k1" "$k2" --frames 1-5x0
check "step 0: refused" bash -c "grep -q 'step' '$work/stderr'"
run 0 "$k1" "$k2" -n 5 -o "$work/old" --frames 2-3 -q
check "the old A-B form still works" test "$(ls "$work/old" | tr '\n' ' ')" = "frame_0002.svg frame_0003.svg "

# A scene file's output.pattern names its frames; -o DIR keeps it, --name replaces it.
python3 - "$src/samples/01_style/scene.json" "$work/pattern_scene.json" "$src/samples/01_style" <<'PY'
import json, os, sys
d = json.load(open(sys.argv[1]))
for l in d.get("layers", []):
    for k in l.get("keys", []):
        if "drawing" in k: k["drawing"] = os.path.join(sys.argv[3], k["drawing"])
for k in d.get("keys", []):
    if "drawing" in k: k["drawing"] = os.path.join(sys.argv[3], k["drawing"])
d["output"] = {"pattern": "take.%03d.json"}
json.dump(d, open(sys.argv[2], "w"))
PY
run 0 "$work/pattern_scene.json" -o "$work/scene_pattern" -q
check "output.pattern: JSON frames named by it" test -f "$work/scene_pattern/take.012.json" -a ! -e "$work/scene_pattern/frame_0012.svg"
run 0 "$work/pattern_scene.json" -o "$work/scene_named" --name shot -q
check "--name replaces a scene's pattern" test -f "$work/scene_named/shot_0012.json"
python3 -c "
import json; d = json.load(open('$work/pattern_scene.json')); d['output'] = {'pattern': 'a##b##'}
json.dump(d, open('$work/bad_pattern.json', 'w'))"
run 3 "$work/bad_pattern.json" -o "$work/bad_pattern"
check "a bad output.pattern: an input error at its JSON pointer" bash -c "grep -q 'bad_pattern.json:/output/pattern: ' '$work/stderr'"

# register -o -: the lattice on stdout.
run 0 register "$k1" "$k2" -o - -q
check "register -o -: a lattice on stdout" bash -c "printf '%s' \"\$1\" | grep -q inbetween-lattice" _ "$out"
check "register -o -: no file named -" test ! -e ./-

# --log json: one JSON object per line, each event documented.
ndjson() {  # ndjson FILE EXPECTED_EVENTS...: every line parses, events in order
  python3 - "$@" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
events = [json.loads(l) for l in lines]
names = [e["event"] for e in events]
want = sys.argv[2:]
compact = [n for i, n in enumerate(names) if i == 0 or names[i - 1] != n or n != "frame"]
if compact != want:
    sys.exit(f"events {compact}, expected {want}")
for e in events:
    keys = {"start": {"command", "inputs", "threads"}, "frame": {"frame", "files", "ms", "review"},
            "warning": {"code", "text"}, "review": {"text", "frames"}, "difference": {"what", "text"},
            "changed": {"jobs", "changed"}, "stats": {"text"},
            "error": {"kind", "file", "location", "text", "exit"}, "summary": {"exit", "files", "seconds"}}[e["event"]]
    if set(e) - {"event"} != keys:
        sys.exit(f"{e['event']}: fields {sorted(e)}")
PY
}
run 0 "$k1" "$k2" -n 3 -o "$work/log" --log json
check "--log json: start, frames, review, summary" ndjson "$work/stderr" start frame review summary
check "--log json: a frame event names its file" bash -c "grep -q '\"frame\":2,\"files\":\[\"$work/log/frame_0002.svg\"\]' '$work/stderr'"
check "--log json: the summary counts the files" bash -c "grep -q '\"event\":\"summary\",\"exit\":0,\"files\":5' '$work/stderr'"
# A warning: keys whose canvases differ.
python3 - "$k2" "$work/wide.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["canvas"]["width"] += 10
json.dump(d, open(sys.argv[2], "w"))
PY
run 0 "$k1" "$work/wide.json" -n 2 -o "$work/logw" --log json
check "--log json with a warning: a warning event with its code" ndjson "$work/stderr" start frame review warning summary
check "--log json: the warning's code" bash -c "grep -q '\"code\":\"canvas-differs\"' '$work/stderr'"
printf '{"format": "inbetween-drawing", "strokes": [' >"$work/broken.json"
run 3 "$k1" "$work/broken.json" --log json -o "$work/logf"
check "--log json, failing run: start, error, summary" ndjson "$work/stderr" start error summary
check "--log json: the error names file and line:col" python3 -c "
import json, sys
e = [json.loads(l) for l in open('$work/stderr')][1]
assert e['kind'] == 'input' and e['file'] == '$work/broken.json' and e['location'] == '1:45' and e['exit'] == 3, e"
run 0 check "$k1" "$k2" -n 3 --golden "$work/gold" --update -q
move_stroke "$work/gold/frame_0002.svg" 2
run 1 check "$k1" "$k2" -n 3 --golden "$work/gold" --log json
check "check --log json: the difference is an event, stdout keeps the summary" \
  ndjson "$work/stderr" start frame difference summary
check "check --log json: the difference names the frame" \
  bash -c "grep -q '\"event\":\"difference\",\"what\":\"frame_0002.svg\",\"text\":\"differs: ' '$work/stderr'"
run 2 "$k1" "$k2" --log json --no-such-option
check "--log json, a command line that does not parse: error, summary" ndjson "$work/stderr" error summary
run 0 "$k1" "$k2" -n 2 -o "$work/logs" --log json --stats
check "--log json --stats: the counts are an event, the stream stays NDJSON" ndjson "$work/stderr" start frame stats stats review summary
run 0 "$k1" "$k2" -n 2 -o "$work/logp" --log json --progress
check "--log json: no progress bar, even with --progress" bash -c "! grep -q 'inbetween: frame' '$work/stderr'"

# --changed-only: edit key 5 of 9 keys, and only intervals 4-5 and 5-6 (jobs
# 3 and 4: frames 13-16 and 17-20 at -n 3) are made again.
mkdir -p "$work/nine"
keys=()
for i in 1 2 3 4 5 6 7 8 9; do
  if [ $((i % 2)) = 1 ]; then cp "$k1" "$work/nine/key$i.json"; else cp "$k2" "$work/nine/key$i.json"; fi
  keys+=("$work/nine/key$i.json")
done
run 0 "${keys[@]}" -n 3 -o "$work/co" --changed-only
check "--changed-only, first run: every interval" bash -c "grep -q -- '--changed-only: 8 of 8 intervals' '$work/stderr'"
check "--changed-only: 33 frames and a manifest" test "$(ls "$work/co" | wc -l)" -eq 33 -a -f "$work/co/.frame.manifest.json"
stat -c '%n %y' "$work"/co/*.svg >"$work/mtimes_before"
cp -r "$work/co" "$work/co_before"
python3 - "$work/nine/key5.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["layers"][0]["strokes"][0]["points"][0][0] += 3
json.dump(d, open(sys.argv[1], "w"))
PY
run 0 "${keys[@]}" -n 3 -o "$work/co" --changed-only
check "--changed-only after editing key 5: intervals 3 and 4 (0-based) only" bash -c \
  "grep -q -- '--changed-only: 2 of 8 intervals to make again: 3, 4$' '$work/stderr'"
stat -c '%n %y' "$work"/co/*.svg >"$work/mtimes_after"
touched=$(diff "$work/mtimes_before" "$work/mtimes_after" | grep '^>' | sed 's#.*/frame_\([0-9]*\)\.svg.*#\1#' | tr '\n' ' ')
check "--changed-only: frames 13-20 rewritten, no other (got: $touched)" test "$touched" = "0013 0014 0015 0016 0017 0018 0019 0020 "
untouched=0
for f in "$work"/co/frame_00{00..12}.svg "$work"/co/frame_00{21..32}.svg; do
  cmp -s "$f" "$work/co_before/$(basename "$f")" || untouched=1
done
check "--changed-only: every other frame keeps its bytes" test "$untouched" -eq 0
run 0 "${keys[@]}" -n 3 -o "$work/co_full" -q
check "--changed-only: the frames are a whole run's" diff -r -x .frame.manifest.json "$work/co_full" "$work/co"
run 0 "${keys[@]}" -n 3 -o "$work/co" --changed-only --log json
check "--changed-only, nothing changed: an empty changed event" bash -c "grep -q '\"event\":\"changed\",\"jobs\":8,\"changed\":\[\]' '$work/stderr'"
rm "$work/co/frame_0002.svg"
run 0 "${keys[@]}" -n 3 -o "$work/co" --changed-only --seed 1
check "--changed-only: a deleted frame's interval is made again" bash -c "grep -q 'intervals to make again: 0$' '$work/stderr'"
check "--changed-only: the deleted frame is back" cmp -s "$work/co/frame_0002.svg" "$work/co_full/frame_0002.svg"
run 0 "${keys[@]}" -n 3 -o "$work/co" --changed-only --seed 2
check "--changed-only with another seed: every interval" bash -c "grep -q -- '8 of 8 intervals' '$work/stderr'"
run 0 "${keys[@]:0:5}" -n 3 -o "$work/co" --changed-only -q
check "--changed-only, a shorter scene: the frames beyond it removed" test "$(ls "$work/co" | wc -l)" -eq 17
run 2 "${keys[@]}" -n 3 -o "$work/co" --changed-only --sheet
check "--changed-only with --sheet: refused, saying why" bash -c "grep -q 'need every frame' '$work/stderr'"
run 2 "${keys[@]}" -n 3 -o "$work/co" --changed-only --frames 1-3

# A farm job reads its own two keys in full and the others as outlines
# (docs/farm.md): its frames are the whole run's, and a key whose strokes
# are broken fails only the jobs that draw it.
mkdir -p "$work/lazy"
for i in 0 1 2 3 4; do cp "$src/samples/04_moving/key$((i % 2 + 1)).json" "$work/lazy/k$i.json"; done
printf '{"format": "inbetween-scene", "version": 1, "inbetweens": 2, "keys": [%s]}' \
  '{"drawing": "k0.json"}, {"drawing": "k1.json"}, {"drawing": "k2.json"}, {"drawing": "k3.json"}, {"drawing": "k4.json"}' \
  >"$work/lazy/scene.json"
run 0 "$work/lazy/scene.json" -o "$work/lazy_all" -q
for job in 0 2 3; do
  run 0 "$work/lazy/scene.json" --interval "$job" -o "$work/lazy_job$job" -q
  check "--interval $job: its frames are the whole run's" \
    bash -c "cd '$work/lazy_job$job' && for f in *.svg; do cmp -s \"\$f\" '$work/lazy_all'/\"\$f\" || exit 1; done"
done
python3 - "$work/lazy/k4.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["layers"][0]["strokes"][0]["points"] = "not points"
json.dump(d, open(sys.argv[1], "w"))
PY
run 0 "$work/lazy/scene.json" --interval 1 -o "$work/lazy_skim" -q
check "a broken key the job does not draw: the job's frames unchanged" \
  bash -c "cd '$work/lazy_skim' && for f in *.svg; do cmp -s \"\$f\" '$work/lazy_all'/\"\$f\" || exit 1; done"
run 3 "$work/lazy/scene.json" --interval 3 -o "$work/lazy_broken" -q
check "a broken key the job draws: its error, naming the file" grep -q "k4.json" "$work/stderr"
run 3 "$work/lazy/scene.json" -o "$work/lazy_broken_all" -q

echo "$passed passed, $failed failed"
test "$failed" -eq 0
