#!/usr/bin/env bash
# Runs the inbetween executable as a pipeline would and checks exit codes,
# error lines, outputs, determinism and that failures leave no files behind.
# Usage: cli_test.sh INBETWEEN SOURCE_DIR
set -u
bin=$1
src=$(cd "$2" && pwd)
k1=$src/samples/01_style/key1.json
k2=$src/samples/01_style/key2.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/../checks.sh"

one_line() { test "$(printf '%s\n' "$err" | wc -l)" -eq 1; }
no_files() { test -z "$(ls -A "$1" 2>/dev/null)"; }

# Help and version.
run 0 --help
check "help names the options" grep -q -- "--strategy" "$work/stdout"
run 0 --version
check "version" test "$out" = "inbetween 0.1.0"

# Success: keys + inbetweens, named files, nothing on stderr when not a terminal.
run 0 "$k1" "$k2" -n 5 -o "$work/a" --threads 1
check "7 frames written" test "$(ls "$work/a" | wc -l)" -eq 7
check "zero-padded names" test -f "$work/a/frame_0006.svg"
check "stderr: the review's summary line only" test "$err" = "inbetween: 0 of 5 frames need review"
check "frames are SVG" grep -q "<svg" "$work/a/frame_0003.svg"

# Same seed, other thread count: byte-identical. Other seed: different.
run 0 "$k1" "$k2" -n 5 -o "$work/b" --threads 2
check "threads do not change output" diff -r "$work/a" "$work/b"
run 0 "$k1" "$k2" -n 5 -o "$work/c" --seed 7
check "another seed changes inbetweens" bash -c "! cmp -s '$work/a/frame_0003.svg' '$work/c/frame_0003.svg'"
check "keys do not depend on the seed" cmp -s "$work/a/frame_0000.svg" "$work/c/frame_0000.svg"

# A frame range writes those frames, byte-identical to the full run.
run 0 "$k1" "$k2" -n 5 -o "$work/d" --frames 2-3 --format svg,json
check "range writes 4 files" test "$(ls "$work/d" | wc -l)" -eq 4
check "range frames identical" cmp -s "$work/a/frame_0002.svg" "$work/d/frame_0002.svg"
run 0 plan "$k1" "$k2" -n 5
check "plan: one job for two keys" test "$out" = "$(printf '0\t0-6')"
run 0 "$k1" "$k2" "$k1" -n 5 -o "$work/iv" --interval 1
check "interval 1 is frames 7..12" test "$(ls "$work/iv" | tr '\n' ' ')" = "frame_0007.svg frame_0008.svg frame_0009.svg frame_0010.svg frame_0011.svg frame_0012.svg "
run 2 "$k1" "$k2" -n 5 -o "$work/iv2" --interval 1
check "interval out of range names the count" grep -q "the scene has 1 intervals" "$work/stderr"
run 2 "$k1" "$k2" -n 5 -o "$work/iv3" --interval 0 --frames 1-2
check "interval and frames exclude each other" test ! -e "$work/iv3"

# Automatic registration: a key 2 moved by (150, 40) px is fitted by default;
# `register` writes that lattice, and using it gives the same frames.
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
for l in d['layers']:
    for s in l['strokes']: s['points'] = [[x + 150, y + 40] for x, y in s['points']]
json.dump(d, open(sys.argv[2], 'w'))" "$k2" "$work/moved.json"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/reg_auto" --stats
check "auto registration is used for moved keys" grep -q "fitted one to 1 " "$work/stderr"
check "no 'no lattice' warning once registered" bash -c "! grep -q 'no lattice' '$work/stderr'"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/reg_none" --register none
check "--register none warns that the keys are not registered" grep -q "no lattice" "$work/stderr"
check "--register none inbetweens in place" bash -c "! cmp -s '$work/reg_auto/frame_0002.svg' '$work/reg_none/frame_0002.svg'"

# The review (docs/metrics.md): keys left 150 px apart are flagged, frame by
# frame, in the summary, the frames, the report and --strict's exit code.
check "review summary names the flagged frames" grep -q "inbetween: 4 of 4 frames need review: 1-4 (ghosting)" "$work/stderr"
check "a flagged SVG frame carries its reasons" grep -q 'data-review="1" data-review-reasons="ghosting=32 px"' "$work/reg_none/frame_0002.svg"
check "an unflagged SVG frame carries no flag" bash -c "! grep -q 'data-review' '$work/reg_auto/frame_0002.svg'"
run 6 "$k1" "$work/moved.json" -n 4 -o "$work/strict" --register none --strict --format json --metrics "$work/strict.csv"
check "--strict: exit 6, the frames written" test -f "$work/strict/frame_0002.json"
check "a flagged JSON frame lists its reasons" python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))['review']
assert r == ['ghosting=32 px'], r" "$work/strict/frame_0002.json"
check "report: review columns" python3 -c "
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r['review'] for r in rows] == ['1'] * 4 + ['0'], rows
assert rows[0]['review_reasons'] == 'ghosting=32 px', rows[0]" "$work/strict.csv"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/flag_j2" --register none --threads 2 --frames 2-3
check "flags are the same whatever the threads or the frame range" cmp -s "$work/reg_none/frame_0002.svg" "$work/flag_j2/frame_0002.svg"
check "the summary counts the frames written" grep -q "inbetween: 2 of 2 frames need review: 2, 3 (ghosting)" "$work/stderr"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/lenient" --register none -q
check "without --strict a flagged run succeeds, and -q keeps it silent" test -z "$err"
run 0 register "$k1" "$work/moved.json" -o "$work/fitted.json"
check "register writes a lattice file" grep -q '"inbetween-lattice"' "$work/fitted.json"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/reg_file" --lattice "$work/fitted.json"
check "the written lattice gives the auto run's frames" diff -r "$work/reg_auto" "$work/reg_file"
run 0 "$k1" "$work/moved.json" -n 4 -o "$work/reg_given" --lattice "$src/samples/04_moving/lattice.json" --extend-lattice
check "a given lattice wins over registration" bash -c "! cmp -s '$work/reg_auto/frame_0002.svg' '$work/reg_given/frame_0002.svg'"
run 2 "$k1" "$k2" -n 4 -o "$work/reg_bad" --register sometimes
check "--register: unknown mode is a usage error" grep -q "auto or none" "$work/stderr"
run 2 register "$k1" "$k1" -o "$k1"
check "register refuses to overwrite its input" grep -q "overwrite the input" "$work/stderr"

# convert: drawings between .json, .svg and .scap by extension, and back.
run 0 convert "$k1" "$work/k1.svg"
run 0 convert "$work/k1.svg" "$work/k1.scap"
run 0 convert "$work/k1.scap" "$work/k1_back.json"
check "convert: json -> svg -> scap -> json keeps the strokes" python3 -c "
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
sa = [s for l in a['layers'] for s in l['strokes']]; sb = [s for l in b['layers'] for s in l['strokes']]
assert len(sa) == len(sb), (len(sa), len(sb))
for x, y in zip(sa, sb):
    assert len(x['points']) == len(y['points'])
    assert all(abs(p - q) <= 1e-3 for u, v in zip(x['points'], y['points']) for p, q in zip(u, v))
" "$k1" "$work/k1_back.json"
run 0 "$work/k1.scap" "$work/k1.svg" -n 1 -o "$work/from_scap"
check "a .scap key inbetweens" test -f "$work/from_scap/frame_0001.svg"
run 2 convert "$k1" "$work/k1.png"
check "convert: unknown output format is a usage error naming it" grep -q "k1.png: output format unknown" "$work/stderr"
check "convert: nothing written for an unknown format" test ! -e "$work/k1.png"
run 2 convert "$work/k1.svg" "$work/k1.svg"
check "convert refuses to overwrite its input" grep -q "output is the input file" "$work/stderr"
printf '#10 10\n{\n1 2\n}\n' >"$work/bad.scap"
run 3 convert "$work/bad.scap" "$work/bad_out.svg"
check "convert: bad .scap names file:line" grep -q "^inbetween: $work/bad.scap:3: expected a point" "$work/stderr"
check "convert: no partial output" test ! -e "$work/bad_out.svg"

# A density grid too large for memory is refused up front, not crashed into.
printf '{"format": "inbetween-drawing", "version": 1, "canvas": {"width": 900000, "height": 900000}, "layers": [{"strokes": [{"points": [[1, 1], [50, 50]]}]}]}\n' >"$work/huge.json"
run 5 "$work/huge.json" "$work/huge.json" -n 1 -o "$work/huge"
check "huge canvas: one line" one_line
check "huge canvas: says why" grep -q "use a larger --cell" "$work/stderr"

# Strategy options.
run 0 "$k1" "$k2" -n 3 -o "$work/e" --strategy 0,0,0
run 2 "$k1" "$k2" -o "$work/f" --strategy 3,3
check "strategy usage error is one line" one_line
check "strategy error names the option" grep -q "^inbetween: --strategy:" "$work/stderr"
check "no output on usage error" no_files "$work/f"

# Usage errors (CLI11) map to 2.
run 2 "$k1" "$k2" --no-such-option
check "unknown option one line" one_line
run 2 "$k1" "$k2" -n -3
run 2
run 2 "$k1"

# Input errors: 3, one line naming the file and where.
run 3 "$k1" "$work/missing.json" -o "$work/g"
check "missing file named" grep -q "^inbetween: $work/missing.json: cannot open" "$work/stderr"
check "no output for bad input" no_files "$work/g"
printf '{"format": "inbetween-drawing", "version": 1,\n "canvas": {"width": 10, "height": 10}, "layers": [}\n' >"$work/bad.json"
run 3 "$k1" "$work/bad.json" -o "$work/g"
check "malformed JSON line:col" grep -q "^inbetween: $work/bad.json:2:.*malformed JSON" "$work/stderr"
check "malformed JSON one line" one_line
printf '{"format": "inbetween-drawing", "version": 1, "canvas": {"width": 10, "height": 10},\n "layers": [{"strokes": [{"points": []}]}]}\n' >"$work/empty.json"
run 3 "$k1" "$work/empty.json" -o "$work/g"
check "empty stroke by pointer" grep -q "^inbetween: $work/empty.json:/layers/0/strokes/0/points: stroke has no points" "$work/stderr"
printf '<?xml version="1.0"?>\n<svg width="10" height="10" viewBox="0 0 -1 5">\n<path d="M 0 0 L 1 1"/>\n</svg>\n' >"$work/bad.svg"
run 3 "$k1" "$work/bad.svg" -o "$work/g"
check "SVG error file:line" grep -q "^inbetween: $work/bad.svg:2: malformed viewBox" "$work/stderr"
# Malformed path data is drawn up to the error (SVG's rule), with a warning.
printf '<svg width="200" height="200">\n<path d="M 10 10 L 150 150 L 1 x" stroke="black"/>\n</svg>\n' >"$work/cut.svg"
run 0 "$work/cut.svg" "$work/cut.svg" -n 1 -o "$work/cut"
check "malformed path: warning with file:line and offset" grep -q "^inbetween: warning: $work/cut.svg:2: malformed path data at byte [0-9]*: .*drawn up to there" "$work/stderr"
check "malformed path: drawn up to the error" grep -q "150 150" "$work/cut/frame_0000.svg"
printf '<svg width="10" height="10"><g>\n</svg>\n' >"$work/badxml.svg"
run 3 "$k1" "$work/badxml.svg" -o "$work/g"
check "XML error file:line" grep -q "^inbetween: $work/badxml.svg:[0-9]*: malformed XML" "$work/stderr"
check "still no output" no_files "$work/g"

# Output errors: 4, and nothing half-written is left behind.
touch "$work/afile"
run 4 "$k1" "$k2" -n 2 -o "$work/afile/sub"
check "unwritable output named" grep -q "^inbetween: $work/afile/sub" "$work/stderr"
mkdir -p "$work/h/frame_0003.svg"  # a folder where frame 3 must go
run 4 "$k1" "$k2" -n 5 -o "$work/h"
check "failed run removes the frames it wrote" test "$(ls "$work/h")" = "frame_0003.svg"
check "no temporary files left" bash -c "! ls -a '$work/h' | grep -q tmp"

# Scene file.
cat >"$work/scene.json" <<JSON
{"format": "inbetween-scene", "version": 1,
 "keys": [{"drawing": "$k1", "frame": 0}, {"drawing": "$k2", "frame": 6}],
 "strategy": {"delta_d": 3, "delta_a": 3, "beta": 0.05}, "seed": 1,
 "output": {"directory": "scene_out"}}
JSON
run 0 "$work/scene.json" --threads 1
check "scene output relative to the scene" cmp -s "$work/a/frame_0003.svg" "$work/scene_out/frame_0003.svg"
printf '{"format": "inbetween-scene", "version": 1, "keys": [{"drawing": "a"}, {"drawing": "b"}], "inbetweens": 2, "sed": 1}\n' >"$work/typo.json"
run 3 "$work/typo.json"
check "unknown scene key by pointer" grep -q "^inbetween: $work/typo.json:/sed: unknown key" "$work/stderr"

# Lattices: a lattice that covers only part of the strokes is an input error
# naming the stroke and point; --extend-lattice extrapolates instead.
cat >"$work/small.lattice.json" <<JSON
{"format": "inbetween-lattice", "version": 1,
 "units": [{"cell": 64, "first": [[200, 100], [264, 100], [264, 164], [200, 164]],
            "second": [[200, 100], [264, 100], [264, 164], [200, 164]], "quads": [[0, 1, 2, 3]]}]}
JSON
m1=$src/samples/04_moving/key1.json
m2=$src/samples/04_moving/key2.json
run 0 "$m1" "$m2" -n 4 -o "$work/m" --lattice "$src/samples/04_moving/lattice.json" --timing ease-in-out
check "lattice run writes 6 frames" test "$(ls "$work/m" | wc -l)" -eq 6
run 3 "$k1" "$k2" -n 2 -o "$work/n" --lattice "$work/small.lattice.json"
check "uncovered point named" grep -q "^inbetween: $k1: stroke [0-9]* point [0-9]* (.*) lies outside every quad" "$work/stderr"
check "uncovered: no output" no_files "$work/n"
run 0 "$k1" "$k2" -n 2 -o "$work/n" --lattice "$work/small.lattice.json" --extend-lattice
printf '{"format": "inbetween-lattice", "version": 1, "units": [{"first": [[0, 0]], "second": [], "quads": []}]}\n' >"$work/bad.lattice.json"
run 3 "$k1" "$k2" -n 2 -o "$work/o" --lattice "$work/bad.lattice.json"
check "lattice error by pointer" grep -q "^inbetween: $work/bad.lattice.json:/units/0/second: has 0 vertices" "$work/stderr"
run 2 "$k1" "$k2" --timing bouncy

# Metrics report: valid CSV, reproducible, read-only for the frames.
run 0 "$k1" "$k2" -n 5 -o "$work/r" --metrics "$work/r.csv" --threads 1
check "report header" test "$(head -1 "$work/r.csv")" = "frame,layer,layer_name,kind,interval,t,strokes,length,L_star,E_f,E_p,E_s,E_m,E_d,key_coverage,median_length,key_median_length,ink_ratio,ink_distance,looseness,registration_mean,registration_p95,part_coverage_min,review,review_reasons"
check "one row per inbetween, one for the key" test "$(wc -l <"$work/r.csv")" -eq 7
check "key row last" test "$(tail -1 "$work/r.csv" | cut -d, -f1,4)" = "6,key"
check "metrics do not change frames" diff -r "$work/a" "$work/r"
run 0 "$k1" "$k2" -n 5 -o "$work/r2" --metrics - --threads 2
check "stdout report identical" test "$out" = "$(cat "$work/r.csv")"
run 0 "$k1" "$k2" -n 5 -o "$work/r3" --metrics - --timings
check "timings column" grep -q ",synthesis_ms$" "$work/stdout"
python3 -c "import csv,sys; rows=[r for r in csv.DictReader(open(sys.argv[1])) if r['kind'] == 'inbetween']; assert len(rows) == 5 and all(0 <= float(r['E_d']) < 0.05 and float(r['key_coverage']) > 0.9 for r in rows)" "$work/r.csv"
check "report parses, E_d < 0.05, key coverage > 0.9" test $? -eq 0

# evaluate: table on stdout, plot and CSV files.
run 0 evaluate "$k1" "$k2" -n 6 --strategies "0,0,0;3,3,0.05;crossfade" --plot "$work/ev/plot.svg" --csv "$work/ev/all.csv" -q
check "evaluate table" grep -q "^crossfade *E_f" "$work/stdout"
check "evaluate plot" grep -q "<polyline" "$work/ev/plot.svg"
check "evaluate csv (inbetween rows of 3 strategies, key rows of 2)" test "$(wc -l <"$work/ev/all.csv")" -eq 21
run 2 evaluate "$k1" "$k2" --strategies "3,3"

# Raster outputs (GL build): PNG per frame, contact sheet, GIF.
if "$bin" --help | grep -q -- "--sheet"; then
  run 0 "$k1" "$k2" -n 3 -o "$work/p" --format svg,png --sheet --gif 12 --scale 0.5 -q
  check "PNG per frame" test "$(ls "$work/p"/frame_[0-9]*.png | wc -l)" -eq 5
  check "PNG signature" bash -c "head -c 4 '$work/p/frame_0002.png' | grep -q PNG"
  check "contact sheet" test -s "$work/p/frame_sheet.png"
  check "GIF with 5 frames" python3 -c "import sys; d=open(sys.argv[1],'rb').read(); sys.exit(0 if d[:6]==b'GIF89a' and d.count(b'\x21\xf9\x04')==5 else 1)" "$work/p/frame.gif"
  run 0 "$k1" "$k2" -n 3 -o "$work/p2" --format png --scale 0.5 --gl osmesa -q
  check "PNG identical across runs and contexts" cmp -s "$work/p/frame_0002.png" "$work/p2/frame_0002.png"
  run 2 "$k1" "$k2" --gl vulkan
  # No driver found is a usage error naming what needs one, not a bug.
  __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json run 2 "$k1" "$k2" -n 1 --format png --gl egl -o "$work/nogl"
  check "no GL driver: one line" one_line
  check "no GL driver: says what needs one" bash -c "grep -q 'SVG and JSON do not' '$work/stderr'"
  # OpenImageIO and OSMesa / EGL are opened only by runs that draw images
  # (docs/performance.md, "Startup"): the loader's own log says what loaded.
  LD_DEBUG=files "$bin" "$k1" "$k2" -n 2 -o "$work/ld_svg" -q 2>"$work/ld_svg.log"
  check "SVG-only run: no OpenImageIO" bash -c "! grep -q 'libOpenImageIO' '$work/ld_svg.log'"
  check "SVG-only run: no OSMesa, EGL or LLVM" bash -c "! grep -Eq 'libOSMesa|libEGL|libLLVM' '$work/ld_svg.log'"
  check "SVG-only run: the loader log is there" grep -q "calling init" "$work/ld_svg.log"
  LD_DEBUG=files "$bin" "$k1" "$k2" -n 2 -o "$work/ld_png" --format png -q 2>"$work/ld_png.log"
  check "PNG run: opens OpenImageIO" grep -q "libOpenImageIO" "$work/ld_png.log"
  check "PNG run: opens a GL driver" bash -c "grep -Eq 'libOSMesa|libEGL' '$work/ld_png.log'"
  # The image module missing: a usage error before any file, naming it.
  INBETWEEN_MODULE_DIR=/nonexistent run 2 "$k1" "$k2" -n 2 --format svg,png -o "$work/nomodule"
  check "no image module: one line" one_line
  check "no image module: names it" bash -c "grep -q 'inbetween_oiio.so' '$work/stderr'"
  check "no image module: no files" no_files "$work/nomodule"
  INBETWEEN_MODULE_DIR=/nonexistent run 0 "$k1" "$k2" -n 2 -o "$work/nomodule_svg" -q
  check "no image module: SVG still works" test -f "$work/nomodule_svg/frame_0002.svg"
fi

# Progress: per frame, only on a terminal or when asked.
run 0 "$k1" "$k2" -n 3 -o "$work/prog" --progress
check "--progress: per frame with time left" bash -c "grep -q 'frame 5/5, .* s left' '$work/stderr'"
check "--progress: counts every frame" test "$(tr '\r' '\n' <"$work/stderr" | grep -c 'inbetween: frame')" -eq 5

# Hostile paths: a device as input is read with a cap, never forever; a
# device as report stays a device; an output never overwrites an input; a
# scene's file-name prefix cannot leave the output folder.
run 3 /dev/zero "$k2" -o "$work/zero"
check "/dev/zero: one line" one_line
check "/dev/zero: names the limit" bash -c "grep -q 'input limit' '$work/stderr'"
check "/dev/zero: no files" no_files "$work/zero"
run 0 "$k1" "$k2" -n 2 -o "$work/devnull" --metrics /dev/null -q
check "/dev/null is still a device" test -c /dev/null
mkdir -p "$work/ow" && cp "$k1" "$work/ow/frame_0000.json" && cp "$k2" "$work/ow/k2.json"
sum=$(cksum <"$work/ow/frame_0000.json")
run 2 "$work/ow/frame_0000.json" "$work/ow/k2.json" -n 2 -o "$work/ow" --format json
check "output = input: refused, one line" one_line
check "output = input: input unchanged" test "$(cksum <"$work/ow/frame_0000.json")" = "$sum"
check "output = input: nothing else written" test "$(ls "$work/ow" | wc -l)" -eq 2
mkdir -p "$work/esc"
printf '{"format": "inbetween-scene", "version": 1, "keys": [{"drawing": "%s", "frame": 0}, {"drawing": "%s", "frame": 3}], "output": {"name": "../escaped"}}' "$k1" "$k2" >"$work/esc/scene.json"
run 3 "$work/esc/scene.json" -o "$work/esc/out"
check "output.name with ../: refused at its JSON pointer" bash -c "grep -q '/output/name' '$work/stderr'"
check "output.name with ../: nothing outside" test -z "$(ls "$work" | grep escaped)"

printf '{"format": "inbetween-scene", "keys": [' >"$work/bad_scene.json"
run 3 "$work/bad_scene.json" -o "$work/bad_scene"
check "malformed scene: its parse error with line:col" bash -c "grep -q 'bad_scene.json:1:[0-9]*: malformed JSON' '$work/stderr'"

# A layer name with invalid UTF-8 and a control character: frames stay well-formed.
printf '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><g id="arm\xff\x01left"><path d="M 10 10 L 90 90"/></g></svg>' >"$work/utf8.svg"
run 0 "$work/utf8.svg" "$work/utf8.svg" -n 1 -o "$work/utf8" --format svg,json -q
python3 -c "
import glob, json, sys, xml.etree.ElementTree as ET
for f in glob.glob(sys.argv[1] + '/*.svg'): ET.parse(f)
for f in glob.glob(sys.argv[1] + '/*.json'): json.load(open(f, encoding='utf-8'))
" "$work/utf8"
check "invalid UTF-8 in a layer name: SVG and JSON frames parse" test $? -eq 0

# Resource limits: exit code 5, one line naming the limit and how to raise it, no files.
run 5 "$k1" "$k2" -n 100000 --candidates 1 -o "$work/limit"
check "frame limit: one line with the option to raise it" bash -c "grep -q -- '--limit frames=N' '$work/stderr'"
check "frame limit: no files" no_files "$work/limit"
run 0 "$k1" "$k2" -n 3 --limit frames=5 -o "$work/limit_ok" -q
run 5 "$k1" "$k2" -n 3 --limit candidate-points-per-key=100 -o "$work/limit2"
run 2 "$k1" "$k2" -n 3 --limit frames=0
python3 -c "import json; print(json.dumps({'format': 'inbetween-drawing', 'version': 1, 'canvas': {'width': 100, 'height': 100}, 'layers': [{'strokes': [{'points': [[i * 1e-4, 0] for i in range(200001)]}]}]}))" >"$work/long_stroke.json"
run 5 "$work/long_stroke.json" "$k2" -n 1 -o "$work/limit3"
check "points-per-stroke limit named" bash -c "grep -q 'points-per-stroke' '$work/stderr'"

for opt in "--cell nan" "--beta nan" "--scale inf" "--key-fade nan" "--filter-level -nan"; do
  run 2 "$k1" "$k2" -n 1 -o "$work/nan_opt" $opt
  check "$opt: one line naming the option" bash -c "grep -q -- '${opt%% *}: not a finite number' '$work/stderr'"
done

# The ink filter: a distance in px or off; anything else is a usage error
# that names the option and leaves nothing behind.
for bad in abc -1 nan 1e9 ""; do
  run 2 "$k1" "$k2" -n 1 -o "$work/ink_bad" --ink-offset "$bad"
  check "--ink-offset '$bad': one line naming the option" bash -c "one_line() { test \$(wc -l <'$work/stderr') -eq 1; }; one_line && grep -q -- '--ink-offset' '$work/stderr'"
  check "--ink-offset '$bad': no files" no_files "$work/ink_bad"
done
run 0 "$k1" "$k2" -n 3 -o "$work/ink_off" --ink-offset off --format json
run 0 "$k1" "$k2" -n 3 -o "$work/ink_paper" --paper --format json
check "--ink-offset off with --paper's other rules is --paper" \
  bash -c "cmp -s <('$bin' '$k1' '$k2' -n 3 -o '$work/ink_p2' --coverage paper --budget paper --key-fade 0 --filter-level 0 --ink-offset off --stamp-step 2.5 --format json -q && cat '$work'/ink_p2/*.json) <(cat '$work'/ink_paper/*.json)"
# --backend auto: the GL backend only where EGL reaches a hardware GPU.
run 0 "$k1" "$k2" -n 3 -o "$work/auto" --backend auto --format json --stats
if grep -q "gl backend" "$work/stderr"; then
  check "--backend auto chose GL (a hardware renderer): its frames are written" bash -c "ls '$work'/auto/*.json >/dev/null"
else
  check "--backend auto on a software renderer or none: the CPU backend" grep -q "cpu backend" "$work/stderr"
  run 0 "$k1" "$k2" -n 3 -o "$work/auto_cpu" --backend cpu --format json
  check "--backend auto is then the CPU backend's frames" bash -c "cmp -s <(cat '$work'/auto/*.json) <(cat '$work'/auto_cpu/*.json)"
fi
run 2 "$k1" "$k2" -n 1 -o "$work/auto_bad" --backend fast
check "--backend fast: names the choices" grep -q "fast not in {cpu,gl,auto}" "$work/stderr"
run 0 "$k1" "$k2" -n 3 -o "$work/ink_wide" --ink-offset 1000 --format json
check "--ink-offset 1000 keeps the paper's candidates" bash -c "cmp -s <(cat '$work'/ink_wide/*.json) <(cat '$work'/ink_off/*.json)"
printf '{"format": "inbetween-scene", "version": 1, "keys": [{"drawing": "%s", "frame": 0}, {"drawing": "%s", "frame": 3}], "parameters": {"ink_offset": "loose"}}' "$k1" "$k2" >"$work/ink_scene.json"
run 3 "$work/ink_scene.json" -o "$work/ink_scene_out"
check "scene ink_offset: pointer in the message" bash -c "grep -q '/parameters/ink_offset' '$work/stderr'"
run 2 "$k1" "$k2" -n 1 -o "$work/consensus_bad" --consensus -2

# The ink budget (default) scales widths only: --budget balanced gives the
# same strokes, points and pressures; a bad name is a usage error.
run 0 "$k1" "$k2" -n 3 -o "$work/budget_ink" --format json
run 0 "$k1" "$k2" -n 3 -o "$work/budget_ink2" --budget ink --format json
check "--budget ink is the default" bash -c "cmp -s <(cat '$work'/budget_ink/*.json) <(cat '$work'/budget_ink2/*.json)"
run 0 "$k1" "$k2" -n 3 -o "$work/budget_bal" --budget balanced --format json
check "--budget ink moves no point of --budget balanced" bash -c "python3 - '$work/budget_bal' '$work/budget_ink' <<'PY'
import json, glob, os, sys
a, b = sys.argv[1:3]
names = sorted(os.path.basename(f) for f in glob.glob(a + '/*.json'))
changed = 0
for n in names:
    fa, fb = (json.load(open(os.path.join(d, n))) for d in (a, b))
    for la, lb in zip(fa['layers'], fb['layers']):
        assert len(la['strokes']) == len(lb['strokes'])
        for sa, sb in zip(la['strokes'], lb['strokes']):
            assert sa['points'] == sb['points'] and sa.get('pressure') == sb.get('pressure')
            changed += sa.get('thickness') != sb.get('thickness')
assert changed > 0, 'no width changed'
PY"
run 2 "$k1" "$k2" -n 1 -o "$work/budget_bad" --budget heavy
check "--budget heavy: names the choices" bash -c "grep -q -- '--budget: heavy not in {ink,balanced,paper}' '$work/stderr'"

# A farm job registers only its own interval; `plan` registers none.
run 0 "$k1" "$work/moved.json" "$k1" "$work/moved.json" -n 2 -o "$work/reg_job" --interval 1 --stats
check "--interval 1 registers its interval only" grep -q "registration checked 1 intervals" "$work/stderr"
run 0 "$k1" "$work/moved.json" "$k1" "$work/moved.json" -n 2 -o "$work/reg_all" --stats
check "the whole run registers all three" grep -q "registration checked 3 intervals" "$work/stderr"
check "the job's frames are the whole run's" bash -c "for f in '$work'/reg_job/*; do cmp -s \"\$f\" '$work/reg_all/'\$(basename \"\$f\") || exit 1; done"

# Output that cannot be written is an error, never a silent success
# (issue: robustness II): stdout full or closed, a failing device, names
# near the file system's limit, outputs that would overwrite an input.
# plan reads the keys' frames only: a drawing it would not parse still plans
# (the job that reads it reports it), a missing one does not.
head -c 40 "$k2" >"$work/truncated.json"
run 0 plan "$k1" "$work/truncated.json" -n 5
check "plan parses no drawing" test "$out" = "$(printf '0\t0-6')"
run 3 plan "$k1" "$work/absent.json" -n 5
check "plan: a missing drawing is named" grep -q "absent.json" "$work/stderr"
run 3 "$k1" "$work/truncated.json" -n 5 --interval 0 -o "$work/trunc_out"
check "the job reports the drawing plan did not parse" grep -q "malformed JSON" "$work/stderr"
"$bin" plan "$k1" "$k2" -n 5 >/dev/full 2>"$work/stderr"; code=$?
check "plan >/dev/full: exit 4" test "$code" -eq 4
check "plan >/dev/full: one line naming stdout" bash -c "test \$(wc -l <'$work/stderr') -eq 1 && grep -q 'stdout: cannot write' '$work/stderr'"
"$bin" plan "$k1" "$k2" -n 5 >&- 2>"$work/stderr"; code=$?
check "plan with stdout closed: exit 4" test "$code" -eq 4
check "plan with stdout closed: says so" grep -q "stdout: cannot write: it is closed" "$work/stderr"
"$bin" "$k1" "$k2" -n 3 -o "$work/full_metrics" --metrics - >/dev/full 2>"$work/stderr"; code=$?
check "--metrics - >/dev/full: exit 4" test "$code" -eq 4
check "--metrics - >/dev/full: no frames land" test ! -e "$work/full_metrics"
"$bin" "$k1" "$k2" -n 3 -o "$work/full_dev" --metrics /dev/full 2>"$work/stderr"; code=$?
check "--metrics /dev/full: exit 4" test "$code" -eq 4
check "--metrics /dev/full: no frames land" test ! -e "$work/full_dev"
ln -s /proc/self/fd/1 "$work/fd1"
run 0 "$k1" "$k2" -n 3 -o "$work/fd1_out" --metrics "$work/fd1"
check "--metrics onto a link to /proc/self/fd/1: the CSV on stdout" bash -c "head -1 '$work/stdout' | grep -q '^frame,layer'"
long=$(printf 'n%.0s' $(seq 240))
run 0 "$k1" "$k2" -n 1 -o "$work/long_name" --name "$long"
check "a 240-character --name: its frames" test -f "$work/long_name/${long}_0001.svg"
cp "$k1" "$work/key_a.json"
run 2 evaluate "$work/key_a.json" "$k2" -n 3 --plot "$work/key_a.json" -q
check "evaluate --plot KEY1: the key is kept" cmp -s "$k1" "$work/key_a.json"
run 2 evaluate "$work/key_a.json" "$k2" -n 3 --csv "$work/key_a.json" --plot "$work/ev_keep/plot.svg" -q
check "evaluate --csv KEY1: the key is kept" cmp -s "$k1" "$work/key_a.json"
check "evaluate --csv KEY1: no plot either" test ! -e "$work/ev_keep"
mkdir -p "$work/lat_scene/out"
run 0 register "$k1" "$k2" -o "$work/lat_scene/out/frame_0001.json"
cp "$work/lat_scene/out/frame_0001.json" "$work/lat_before.json"
printf '{"format": "inbetween-scene", "version": 1, "keys": [{"drawing": "%s", "frame": 0}, {"drawing": "%s", "frame": 2}], "intervals": [{"lattice": "out/frame_0001.json"}]}' "$k1" "$k2" >"$work/lat_scene/scene.json"
run 2 "$work/lat_scene/scene.json" -o "$work/lat_scene/out" --format json
check "a frame that would overwrite the scene's lattice: usage error" grep -q "frame_0001.json" "$work/stderr"
check "the scene's lattice is kept" cmp -s "$work/lat_before.json" "$work/lat_scene/out/frame_0001.json"

# `register` with nothing to fit refuses instead of writing an identity lattice.
python3 -c "import json; print(json.dumps({'format': 'inbetween-drawing', 'version': 1, 'canvas': {'width': 100, 'height': 100}, 'layers': [{'strokes': [{'points': [[10, 10]]}]}]}))" >"$work/one_point.json"
python3 -c "import json; print(json.dumps({'format': 'inbetween-drawing', 'version': 1, 'canvas': {'width': 100, 'height': 100}, 'layers': [{'strokes': []}]}))" >"$work/no_strokes.json"
run 3 register "$work/one_point.json" "$k2" -o "$work/reg_one.json"
check "register: a one-point key is named" grep -q "one_point.json: has one point" "$work/stderr"
check "register: no lattice written" test ! -e "$work/reg_one.json"
run 3 register "$k1" "$work/no_strokes.json" -o "$work/reg_none.json"
check "register: a key without strokes is named" grep -q "no_strokes.json: has no strokes" "$work/stderr"

# Frames read back as they were written: widths beyond the readers' limit
# are clamped on write; an all-zero-pressure drawing survives .scap.
python3 -c "import json; print(json.dumps({'format': 'inbetween-drawing', 'version': 1, 'canvas': {'width': 100, 'height': 100}, 'layers': [{'strokes': [{'points': [[10, 10], [50, 50]], 'pressure': [0, 0], 'thickness': 3}]}]}))" >"$work/zero_p.json"
run 0 convert "$work/zero_p.json" "$work/zero_p.scap"
run 0 convert "$work/zero_p.scap" "$work/zero_p_back.json"
check "all-zero pressure reads back from .scap at width 0" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['layers'][0]['strokes'][0]
sys.exit(0 if max(s.get('thickness', 1) * p for p in s.get('pressure', [1, 1])) == 0 else 1)" "$work/zero_p_back.json"
python3 -c "import json; print(json.dumps({'format': 'inbetween-drawing', 'version': 1, 'canvas': {'width': 100, 'height': 100}, 'layers': [{'strokes': [{'points': [[10, 10], [50, 50]], 'pressure': [1e6, 1e6], 'thickness': 1e6}]}]}))" >"$work/wide.json"
run 0 convert "$work/wide.json" "$work/wide.svg"
check "a width beyond 1e6 is written as 1e6" grep -q 'stroke-width="1000000"' "$work/wide.svg"
run 0 convert "$work/wide.svg" "$work/wide_back.json"
check "and reads back as written" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['layers'][0]['strokes'][0]
sys.exit(0 if abs(s.get('thickness', 1) * max(s.get('pressure', [1])) - 1e6) < 1 else 1)" "$work/wide_back.json"

# Frite documents (skipped without ../shared).
frite=$src/../shared/data/frite/spiral/spiral.xml
if [ -f "$frite" ]; then
  run 0 "$frite" -o "$work/frite" -q
  run 0 "$frite" -o "$work/frite_warn"
  check "Frite: elements knowingly unused are one warning line" \
    test "$(grep -c 'not used by inbetween' "$work/stderr")" -eq 1
  run 0 "$frite" -o "$work/frite_verbose" --verbose
  check "Frite --verbose: one note per unused kind, with its line" \
    bash -c "test \$(grep -c '^inbetween: note: .*spiral.xml:[0-9]*: ignoring <' '$work/stderr') -gt 3"
  check "Frite frames 1..31" test "$(ls "$work/frite" | wc -l)" -eq 31
  run 0 convert "$frite" "$work/converted" -q
  check "converted scene" test -f "$work/converted/scene.json"
  run 0 "$work/converted/scene.json" -o "$work/frite2" -q
  cp "$frite" "$work/doc.xml"
  mkdir -p "$work/conv_link"
  ln -s "$work/doc.xml" "$work/conv_link/scene.json"
  run 2 convert "$work/doc.xml" "$work/conv_link" -q
  check "convert into a folder whose scene.json links to the document: refused" cmp -s "$frite" "$work/doc.xml"

  check "converted scene gives the same frames" diff -r "$work/frite" "$work/frite2"
  run 2 "$frite" -n 3
  # A NaN thickness is refused at the reader, not written as stroke-width="nan".
  sed '0,/thickness="[^"]*"/s//thickness="nan"/' "$frite" >"$work/nan.xml"
  run 3 "$work/nan.xml" -o "$work/nan" -q
  check "NaN thickness: one line naming the file and line" bash -c "grep -q '^inbetween: .*nan.xml:[0-9]*: .*thickness' '$work/stderr'"
  check "NaN thickness: no files" no_files "$work/nan"
fi

# The parameter table (docs/cli.md, "Parameters", which a unit test holds to
# the library's table): every option in it is in --help, takes its default
# as given, and refuses a value out of range with exit 2 and no files.
"$bin" --help >"$work/help.txt"
python3 - "$src/docs/cli.md" >"$work/parameters.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
rows = text[text.index("<!-- parameters:begin"):text.index("<!-- parameters:end")].splitlines()[3:]
for r in rows:
    cells = [c.strip() for c in r.strip("|").split("|")]
    if cells[1] != "—":
        print(cells[1].strip("`"), cells[3] if re.fullmatch(r"[a-z0-9.]+", cells[3]) else "-", cells[2].split(",")[0])
PY
check "the docs' parameter table has options" test "$(wc -l <"$work/parameters.txt")" -ge 15
while read -r flag default values; do
  check "$flag is in --help" grep -q -- "$flag" "$work/help.txt"
  if [ "$values" = flag ]; then
    run 0 "$k1" "$k2" -n 1 -o "$work/param_ok" "$flag" -q
  elif [ "$default" != "-" ]; then
    run 0 "$k1" "$k2" -n 1 -o "$work/param_ok" "$flag" "$default" -q
  fi
  [ "$values" = flag ] && continue
  run 2 "$k1" "$k2" -n 1 -o "$work/param_bad" "$flag" 1e300
  check "$flag 1e300: refused, naming the option" grep -q -- "$flag" "$work/stderr"
  check "$flag 1e300: no files" no_files "$work/param_bad"
done <"$work/parameters.txt"

echo "$passed passed, $failed failed"
test "$failed" -eq 0
