#!/usr/bin/env bash
# The HTML pages in a real headless browser (Debian's chromium-headless-shell
# or chromium): a run's flipbook (--format html) plays, steps and shows the
# onion skin; a failed check's report (index.html) marks the differing frame.
# Screenshots are kept in OUT_DIR. Exit 77 (ctest: skipped) with a message
# where no browser is installed.
#   tests/cli/report_test.sh INBETWEEN SOURCE_DIR OUT_DIR
set -u
bin=$(realpath "$1")
src=$(cd "$2" && pwd)
shots=$3
browser=$(command -v chromium-headless-shell || command -v chromium || true)
[ -n "$browser" ] || { echo "report_test: skipped: no chromium-headless-shell or chromium installed"; exit 77; }
mkdir -p "$shots"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/../checks.sh"
# The page's DOM after it ran for a second of virtual time; its <body> tag.
dom() { timeout 60 "$browser" --headless --no-sandbox --disable-gpu --virtual-time-budget="${2:-1000}" --dump-dom "$1" 2>/dev/null; }
body() { dom "$@" | grep -o '<body[^>]*>'; }
shot() { timeout 60 "$browser" --headless --no-sandbox --disable-gpu --window-size=1400,1000 --screenshot="$2" "$1" >/dev/null 2>&1; }
scene=$src/samples/01_style/scene.json

"$bin" "$scene" --format html -q -o "$work/run" || exit 1
page="file://$work/run/frame.html"
b=$(body "$page")
check "the flipbook opens on the first frame, paused" bash -c "grep -q 'data-frame=\"0\"' <<<'$b' && grep -q 'data-playing=\"no\"' <<<'$b'"
b=$(body "$page#autoplay" 1500)
frame=$(sed -n 's/.*data-frame="\([0-9]*\)".*/\1/p' <<<"$b")
check "play: the shown frame advances (frame $frame after 1.5 s)" test "${frame:-0}" -gt 5
b=$(body "$page#step=3")
check "step: three steps show frame 3" grep -q 'data-frame="3"' <<<"$b"
b=$(body "$page#frame=12&onion")
check "onion skin: switched on" grep -q 'data-onion="on"' <<<"$b"
check "onion skin: the neighbouring frames are drawn" test "$(dom "$page#frame=12&onion" | grep -o 'class="onion onion-[a-z]*"><svg' | wc -l)" -eq 2
check "the keys are marked on the timeline" test "$(dom "$page" | grep -o 'class="tick key' | wc -l)" -eq 2
shot "$page#frame=12&onion" "$shots/flipbook.png"
check "flipbook screenshot saved" test -s "$shots/flipbook.png"

# A failed check: frame 12's first stroke moved by 4 px in the approved folder.
"$bin" check "$scene" --golden "$work/gold" --update -q >/dev/null || exit 1
move_stroke "$work/gold/frame_0012.svg" 4
"$bin" check "$scene" --golden "$work/gold" --bounds "$src/samples/01_style/bounds.json" --report "$work/report" -q >/dev/null
check "the failed check exits 1" test $? -eq 1
report="file://$work/report/index.html"
d=$(dom "$report")
check "the report marks exactly one differing frame" test "$(grep -o 'class="tick differs' <<<"$d" | wc -l)" -eq 1
check "the marked frame is frame 12" grep -q 'title="frame 12: [0-9.]*% of the ink moved more than 0.5 px (up to [0-9.]* px)' <<<"$d"
check "the report plots the metrics with their bounds" test "$(grep -o 'class="bound"' <<<"$d" | wc -l)" -ge 4
check "the report plots the approved metrics beside this run's" \
  test "$(grep -o 'class="approved"' <<<"$d" | wc -l)" -ge 4 -a "$(grep -o 'class="made"' <<<"$d" | wc -l)" -ge 4
check "the report shows approved, new and their overlay" test "$(dom "$report#frame=12" | grep -o '<h2>[a-z]*' | sort -u | wc -l)" -eq 3
shot "$report#frame=12" "$shots/check_report.png"
check "report screenshot saved" test -s "$shots/check_report.png"

# The review: keys left 150 px apart, unregistered, flag every inbetween; the
# flipbook and the check's page mark them and list them, and the list jumps.
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
for l in d['layers']:
    for s in l['strokes']: s['points'] = [[x + 150, y + 40] for x, y in s['points']]
json.dump(d, open(sys.argv[2], 'w'))" "$src/samples/01_style/key2.json" "$work/moved.json"
"$bin" "$src/samples/01_style/key1.json" "$work/moved.json" -n 4 --register none --format svg,html -q -o "$work/flagged" || exit 1
page="file://$work/flagged/frame.html"
d=$(dom "$page")
check "flipbook: every flagged inbetween marked on the timeline" test "$(grep -o 'class="tick review' <<<"$d" | wc -l)" -eq 4
check "flipbook: the keys are not marked" test "$(grep -o 'class="tick key' <<<"$d" | wc -l)" -eq 2
check "flipbook: a needs-review list of the four frames" test "$(grep -o 'class="review-frame"' <<<"$d" | wc -l)" -eq 4
check "flipbook: the list says why" grep -q 'frame 2: ghosting=32 px' <<<"$d"
b=$(body "$page#review=2")
check "flipbook: the list's third entry jumps to frame 3" grep -q 'data-frame="3"' <<<"$b"
check "flipbook: the shown frame's reasons" grep -q 'needs review: ghosting=32 px' <<<"$(dom "$page#review=2")"
shot "$page#review=1" "$shots/flipbook_review.png"
"$bin" check "$src/samples/01_style/key1.json" "$work/moved.json" -n 4 --register none --golden "$work/gold2" --update -q >/dev/null || exit 1
"$bin" check "$src/samples/01_style/key1.json" "$work/moved.json" -n 4 --register none --golden "$work/gold2" --report "$work/report2" -q >/dev/null
report="file://$work/report2/index.html"
d=$(dom "$report")
check "check's page: the flagged frames marked" test "$(grep -o 'class="tick review' <<<"$d" | wc -l)" -eq 4
check "check's page: and listed" test "$(grep -o 'class="review-frame"' <<<"$d" | wc -l)" -eq 4
shot "$report#review=0" "$shots/check_review.png"
# A PNG that differs: its heat map beside the drawings. The approved frame
# 12's PNG is frame 11's.
"$bin" check "$scene" --format svg,png --golden "$work/gold3" --update -q >/dev/null || exit 1
cp "$work/gold3/frame_0011.png" "$work/gold3/frame_0012.png"
"$bin" check "$scene" --format svg,png --golden "$work/gold3" --report "$work/report3" -q >/dev/null
check "a differing PNG fails the check" test $? -eq 1
d=$(dom "file://$work/report3/index.html#frame=12")
check "the PNG's heat map is shown at its frame" grep -q '<img class="heat" src="data:image/png;base64,' <<<"$d"
check "the frame is marked with the PNG's verdict" grep -q 'title="frame 12: PNG: [0-9.]*% of pixels differ' <<<"$d"
check "no heat map at an identical frame" bash -c "! grep -q 'class=\"heat\"' <<<\"\$(dom 'file://$work/report3/index.html#frame=11')\""
shot "file://$work/report3/index.html#frame=12" "$shots/check_heat_map.png"

echo "report_test: $passed passed, $failed failed (screenshots in $shots)"
[ "$failed" -eq 0 ]
