#!/usr/bin/env bash
# `inbetween check` as a studio's CI runs it (docs/check.md): approve a
# sample's frames, check them unchanged, a stroke moved by 2 px (fails naming
# the frame; passes with --tolerance 3), a broken bound (fails with its
# numbers), --update, an update killed mid-run (the old approved files stay),
# bad approved folders, and the JUnit report (parsed and checked against the
# structure JUnit readers expect).
#   tests/cli/check_test.sh INBETWEEN SOURCE_DIR
set -u
bin=$(realpath "$1")
src=$(cd "$2" && pwd)
scene=$src/samples/01_style/scene.json
bounds=$src/samples/01_style/bounds.json
large=$src/samples/07_table2_large/scene.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/../checks.sh"

gold=$work/gold
run 0 check "$scene" --golden "$gold" --update
check "--update approves the run's frames and report" test "$(ls "$gold" | wc -l)" -eq 27
check "--update says how many" grep -q "27 files approved" "$work/stdout"
run 0 check "$scene" --golden "$gold" --bounds "$bounds" --report "$work/report"
check "unchanged: one summary line" test "$out" = "check: 27 files, 27 identical, 0 within tolerance, 0 differ; bounds ok"
check "unchanged: JUnit report written" test -f "$work/report/junit.xml"

cp -r "$gold" "$work/gold_before"
move_stroke "$gold/frame_0012.svg" 2
run 1 check "$scene" --golden "$gold" --report "$work/report"
check "a stroke moved 2 px: the frame is named, with the share of ink moved" \
  grep -q "frame_0012.svg differs: [0-9.]*% of the ink moved more than 0.5 px (up to 2 px)" "$work/stderr"
check "a stroke moved 2 px: summary" test "$out" = "check: 27 files, 26 identical, 0 within tolerance, 1 differ"
python3 - "$work/report/junit.xml" <<'PY' || check "the JUnit report has the structure JUnit readers expect" false
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
total = fails = 0
for suite in root:
    assert suite.tag == "testsuite" and suite.get("name")
    cases = list(suite)
    assert int(suite.get("tests")) == len(cases)
    f = sum(1 for c in cases if c.find("failure") is not None)
    assert int(suite.get("failures")) == f and int(suite.get("errors")) == 0
    for c in cases:
        assert c.tag == "testcase" and c.get("name") and c.get("classname")
        for child in c:
            assert child.tag == "failure" and child.get("message") and child.get("type")
    total += len(cases); fails += f
assert int(root.get("tests")) == total and int(root.get("failures")) == fails == 1
failure = root.find(".//testcase[@name='frame_0012.svg']/failure")
assert failure is not None and "(up to 2 px)" in failure.get("message"), "the differing frame is the failure"
PY
run 0 check "$scene" --golden "$gold" --tolerance 3
check "a stroke moved 2 px passes with --tolerance 3" test "$out" = "check: 27 files, 26 identical, 1 within tolerance, 0 differ"
cp "$work/gold_before/frame_0012.svg" "$gold/frame_0012.svg"
reverse_strokes "$gold/frame_0012.svg"
run 0 check "$scene" --golden "$gold"
check "the same drawing in another stroke order: within tolerance" \
  test "$out" = "check: 27 files, 26 identical, 1 within tolerance, 0 differ"

echo '{"E_d_max": 0.00001, "key_coverage_min": 0.9999}' >"$work/tight.json"
run 1 check "$scene" --golden "$work/gold_before" --bounds "$work/tight.json" 2>/dev/null
check "a broken bound: its numbers" grep -q "bound E_d_max broken: max E_d 0\.0[0-9]*, bound 1e-05" "$work/stderr"
check "a broken bound: summary" test "$out" = "check: 27 files, 27 identical, 0 within tolerance, 0 differ; 2 bounds broken"

run 0 check "$scene" --golden "$gold" --update
run 0 check "$scene" --golden "$gold"
check "after --update the check passes" test "$out" = "check: 27 files, 27 identical, 0 within tolerance, 0 differ"

# A selection of approved files (--partial): only those are compared.
mkdir -p "$work/some"
cp "$work/gold_before/frame_0003.svg" "$work/gold_before/metrics.csv" "$work/some/"
run 0 check "$scene" --golden "$work/some" --partial
check "--partial compares the selection only" test "$out" = "check: 2 files, 2 identical, 0 within tolerance, 0 differ (25 more not compared)"
run 1 check "$scene" --golden "$work/some"
check "without --partial the rest is not approved" grep -q "frame_0004.svg was made by the run, but is not approved" "$work/stderr"
run 0 check "$scene" --golden "$work/some" --partial --update
check "--update --partial keeps the selection" test "$(ls "$work/some" | wc -l)" -eq 2

# An update killed while it runs leaves the approved files as they were.
"$bin" check "$large" --golden "$work/gold_large" --update -q -j 1 >/dev/null || exit 1
cp -r "$work/gold_large" "$work/gold_large_before"
# (Its temporary folder, which a killed process cannot remove, goes under $work.)
TMPDIR=$work "$bin" check "$large" --golden "$work/gold_large" --update -q -j 1 --seed 99 &  # other frames, if it landed
pid=$!
sleep 0.3
kill -9 "$pid" 2>/dev/null
killed=$?
wait "$pid" 2>/dev/null
check "the update was killed while it ran" test "$killed" -eq 0
check "an update killed mid-run keeps the old approved files" diff -r "$work/gold_large_before" "$work/gold_large"
check "an update killed mid-run leaves no staging folder" test -z "$(ls -A "$work" | grep inbetween-update)"

# Bad approved folders.
cp -r "$work/gold_before" "$work/bad"
rm "$work/bad/frame_0003.svg"
cp "$work/bad/frame_0001.svg" "$work/bad/frame_0099.svg"
run 1 check "$scene" --golden "$work/bad"
check "an approved frame the run does not make is named" grep -q "frame_0099.svg is approved, but the run did not make it" "$work/stderr"
check "a frame that is not approved is named" grep -q "frame_0003.svg was made by the run, but is not approved" "$work/stderr"
echo "not svg" >"$work/bad/frame_0005.svg"
run 3 check "$scene" --golden "$work/bad"
check "an approved frame that is not SVG: input error naming it" grep -q "frame_0005.svg: is not a frame this tool reads" "$work/stderr"
run 3 check "$scene" --golden "$work/nowhere"
check "a missing approved folder: input error" grep -q "nowhere: is not a folder of approved frames" "$work/stderr"
run 2 check "$scene"
check "--golden is required" grep -q -- "--golden" "$work/stderr"

echo "check_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
