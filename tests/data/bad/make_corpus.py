#!/usr/bin/env python3
"""Writes the bad-input corpus: one small hostile, malformed or extreme input
per file beside this script, and cases.tsv: file, extra arguments, expected
exit code, a fragment the one-line error must hold. Run it again after adding
a case; tests/data/bad/run_corpus.py runs every case (ctest: bad_inputs).

Exit codes (docs/cli.md): 2 usage, 3 input, 5 resource limit."""
import json
import pathlib

here = pathlib.Path(__file__).resolve().parent
cases = []


def drawing(strokes, width=100, height=100, **extra):
    d = {"format": "inbetween-drawing", "version": 1, "canvas": {"width": width, "height": height},
         "layers": [{"strokes": strokes}]}
    d.update(extra)
    return d


LINE = {"points": [[10, 10], [50, 50], [90, 20]]}
GOOD = json.dumps(drawing([LINE]))


def case(name, text, code, fragment, args="", partner=True):
    """A key file `name` with `text`; run as the first of two keys (the
    second a good one) unless partner is False (then alone)."""
    (here / name).write_text(text)
    cases.append((name, ("@good " if partner else "") + args, code, fragment))


(here / "good.json").write_text(GOOD)

# JSON key drawings.
case("json_truncated.json", GOOD[:40], 3, "malformed JSON")
case("json_empty.json", "", 3, "malformed JSON")
case("json_not_object.json", "[1, 2, 3]", 3, "")
case("json_wrong_format.json", GOOD.replace("inbetween-drawing", "inbetween-drawinx"), 3, "format")
case("json_no_layers.json", json.dumps({"format": "inbetween-drawing", "version": 1,
                                        "canvas": {"width": 10, "height": 10}}), 3, "layers")
case("json_nan.json", GOOD.replace("[10, 10]", "[NaN, 10]"), 3, "malformed JSON")
case("json_overflow.json", GOOD.replace("[10, 10]", "[1e999, 10]"), 3, "")
case("json_far.json", GOOD.replace("[10, 10]", "[1e8, 10]"), 3, "/layers/0/strokes/0/points")
case("json_string_coord.json", GOOD.replace("[10, 10]", '["10", 10]'), 3, "/layers/0/strokes/0/points/0")
case("json_empty_points.json", json.dumps(drawing([{"points": []}])), 3, "/layers/0/strokes/0/points")
case("json_triple.json", GOOD.replace("[10, 10]", "[10, 10, 10]"), 3, "/layers/0/strokes/0/points/0")
case("json_negative_width.json", json.dumps(drawing([LINE], width=-5)), 3, "/canvas/width")
case("json_huge_canvas.json", json.dumps(drawing([LINE], width=2e10, height=2e10)), 3, "/canvas")
case("json_bad_color.json", json.dumps(drawing([dict(LINE, color="#zz0000")])), 3, "color")
case("json_negative_thickness.json", json.dumps(drawing([dict(LINE, thickness=-1)])), 3, "thickness")
case("json_nan_pressure.json", GOOD.replace('"points"', '"pressure": [1, "x", 1], "points"'), 3, "pressure")
case("json_trailing.json", GOOD + " }", 3, "malformed JSON")
case("json_deep.json", "[" * 100000 + "]" * 100000, 3, "")
case("json_unknown_member.json", json.dumps(drawing([dict(LINE, widht=3)])), 3, "widht")
case("json_version.json", GOOD.replace('"version": 1', '"version": 7'), 3, "version")

# SVG key drawings.
SVG = '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><path d="M 10 10 L 90 90"/></svg>'
case("svg_truncated.svg", SVG[:50], 3, "")
case("svg_not_svg.svg", '<html><body/></html>', 3, "svg")
case("svg_entity_bomb.svg", '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">'
     '<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>'
     '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><title>&c;</title>'
     '<path d="M 10 10 L 90 90"/></svg>', 0, "")  # entities are never expanded
case("svg_external_entity.svg", '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]>'
     '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><title>&x;</title>'
     '<path d="M 10 10 L 90 90"/></svg>', 0, "")  # nor read from anywhere
# Malformed path data draws the path up to the error (SVG), with a warning.
case("svg_bad_path.svg", SVG.replace("M 10 10 L 90 90", "M 10 10 L 90 x"), 0, "")
case("svg_bad_transform.svg", SVG.replace("<path", '<path transform="rotate(nan)"'), 3, "")
case("svg_far.svg", SVG.replace("L 90 90", "L 9e9 90"), 3, "")
case("svg_huge_canvas.svg", SVG.replace('width="100" height="100"', 'width="3e10" height="3e10"'), 3, "canvas")
case("svg_large_canvas.svg", SVG.replace('width="100" height="100"', 'width="1e6" height="1e6"'), 5, "grid-cells")
case("svg_no_size.svg", '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 10 10 L 90 90"/></svg>', 3, "viewBox")
case("svg_empty.svg", '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"/>', 0, "")
case("svg_binary.svg", "\x00\x01\x02<svg", 3, "")

# Scene files (run alone).
KEYS = [{"drawing": "good.json", "frame": 0}, {"drawing": "good.json", "frame": 4}]


def scene(**members):
    s = {"format": "inbetween-scene", "version": 1, "keys": KEYS}
    s.update(members)
    return json.dumps(s)


case("scene_truncated.json", scene()[:-3].replace("inbetween-scene", "inbetween-scene"), 3, "malformed JSON",
     partner=False)
case("scene_unknown_member.json", scene(colour=1), 3, "colour", partner=False)
case("scene_missing_key.json", scene(keys=[{"drawing": "missing.json", "frame": 0}, KEYS[1]]), 3, "missing.json",
     partner=False)
case("scene_decreasing.json", scene(keys=[{"drawing": "good.json", "frame": 4}, {"drawing": "good.json", "frame": 2}]),
     3, "", partner=False)
case("scene_negative_frame.json", scene(keys=[{"drawing": "good.json", "frame": -3}, KEYS[1]]), 3, "/keys/0/frame",
     partner=False)
case("scene_name_escape.json", scene(output={"name": "../escaped"}), 3, "/output/name", partner=False)
case("scene_name_nul.json", scene(output={"name": "a\u0000b"}), 3, "/output/name", partner=False)
case("scene_bad_strategy.json", scene(strategy="3,3"), 3, "/strategy", partner=False)
case("scene_cell_zero.json", scene(parameters={"lattice_cell": 0}), 3, "/parameters/lattice_cell", partner=False)
case("scene_candidates_huge.json", scene(parameters={"candidates_per_stroke": 1000000}), 3,
     "/parameters/candidates_per_stroke", partner=False)
case("scene_bad_coverage.json", scene(parameters={"coverage": "most"}), 3, "/parameters/coverage", partner=False)
case("scene_bad_budget.json", scene(parameters={"budget": 3}), 3, "/parameters/budget", partner=False)
case("scene_missing_lattice.json", scene(intervals=[{"lattice": "nowhere.json"}]), 3, "nowhere.json",
     partner=False)
case("scene_one_key.json", scene(keys=KEYS[:1]), 3, "", partner=False)

# Lattice files (given with --lattice to two good keys).
LATTICE = {"format": "inbetween-lattice", "version": 1, "units": [{"cell": 32, "quads": [[0, 1, 2, 3]],
           "first": [[0, 0], [100, 0], [100, 100], [0, 100]], "second": [[0, 0], [100, 0], [100, 100], [0, 100]]}]}


def lattice_case(name, lattice, code, fragment):
    (here / name).write_text(json.dumps(lattice) if not isinstance(lattice, str) else lattice)
    cases.append(("good.json", f"@good --lattice @{name}", code, fragment))


lattice_case("lattice_truncated.json", json.dumps(LATTICE)[:30], 3, "malformed JSON")
bad = json.loads(json.dumps(LATTICE))
bad["units"][0]["quads"] = [[0, 1, 2, 9]]
lattice_case("lattice_bad_index.json", bad, 3, "/units/0/quads/0")
bad = json.loads(json.dumps(LATTICE))
bad["units"][0]["second"] = bad["units"][0]["second"][:3]
lattice_case("lattice_count.json", bad, 3, "/units/0/second")
bad = json.loads(json.dumps(LATTICE))
bad["units"][0]["first"][0] = [1e300, 0]
lattice_case("lattice_far.json", bad, 3, "/units/0/first/0")
bad = json.loads(json.dumps(LATTICE))
bad["units"][0]["first"] = [[x * 0.01, y * 0.01] for x, y in bad["units"][0]["first"]]
lattice_case("lattice_uncovered.json", bad, 3, "outside")

# Frite documents (run alone): a minimal valid document, then broken copies.
FRITE = ('<!DOCTYPE FriteDocument>\n<document><editor width="100" height="100"><layer name="l" id="1">'
         '<vectorkeyframe frame="0"><strokes size="1"><stroke id="0" size="3" thickness="2">'
         '10 10 0 1 20 20 0 1 30 10 0 1</stroke></strokes></vectorkeyframe>'
         '<vectorkeyframe frame="4"><strokes size="1"><stroke id="0" size="3" thickness="2">'
         '10 10 0 1 20 20 0 1 30 10 0 1</stroke></strokes></vectorkeyframe></layer></editor></document>')
(here / "frite_ok.xml").write_text(FRITE)
cases.append(("frite_ok.xml", "", 0, ""))
case("frite_truncated.xml", FRITE[:80], 3, "", partner=False)
case("frite_nan_thickness.xml", FRITE.replace('thickness="2"', 'thickness="nan"', 1), 3, "thickness", partner=False)
case("frite_size_mismatch.xml", FRITE.replace('size="3"', 'size="4"', 1), 3, "numbers for size", partner=False)
case("frite_far.xml", FRITE.replace("10 10 0 1", "1e300 10 0 1", 1), 3, "1e7", partner=False)
case("frite_huge_canvas.xml", FRITE.replace('height="100"', 'height="1e18"', 1), 3, "larger than 1e6", partner=False)
case("frite_negative_frame.xml", FRITE.replace('frame="0"', 'frame="-10"', 1), 3, "frame numbers", partner=False)
case("frite_huge_frame.xml", FRITE.replace('frame="4"', 'frame="3000000000"', 1), 3, "frame numbers", partner=False)
case("frite_no_editor.xml", FRITE.replace("<editor", "<editr").replace("</editor>", "</editr>"), 3, "", partner=False)
case("frite_no_keys.xml", '<!DOCTYPE FriteDocument>\n<document><editor width="100" height="100">'
     '<layer name="l" id="1"></layer></editor></document>', 3, "keyframes", partner=False)
case("frite_word.xml", FRITE.replace("20 20 0 1", "20 twenty 0 1", 1), 3, "not a number", partner=False)

# Command lines (two good keys).
for name, args, code, fragment in [
    ("cli_negative_n", "-n -1", 2, ""),
    ("cli_unknown_option", "--frobnicate", 2, "frobnicate"),
    ("cli_bad_frames", "--frames 5-2", 2, "--frames"),
    ("cli_bad_strategy", "--strategy 1,2", 2, "--strategy"),
    ("cli_nan_cell", "--cell nan", 2, "--cell"),
    ("cli_nan_beta", "--beta nan", 2, "--beta"),
    ("cli_bad_name", "--name a/b", 2, "--name"),
    ("cli_bad_limit", "--limit frames=-1", 2, "--limit"),
    ("cli_bad_coverage", "--coverage most", 2, "--coverage"),
    ("cli_limit_frames", "-n 100000", 5, "--limit frames=N"),
    ("cli_limit_strokes", "--limit strokes-per-key=0", 2, "--limit"),
    ("cli_limit_points", "--limit points-per-stroke=2", 5, "points-per-stroke"),
    ("cli_limit_candidates", "--limit candidate-points-per-key=10", 5, "candidate-points-per-key"),
    ("cli_limit_lattice", "--lattice @lattice_ok.json --limit lattice-quads=0", 2, "--limit"),
]:
    cases.append(("good.json", "@good " + args, code, fragment))
(here / "lattice_ok.json").write_text(json.dumps(LATTICE))
cases.append(("good.json", "@good --lattice @lattice_ok.json --limit lattice-quads=1", 0, ""))
cases.append(("/dev/zero", "@good", 3, "input limit"))
cases.append(("missing_file.json", "@good", 3, "missing_file.json"))
cases.append((".", "@good", 3, "directory"))

with open(here / "cases.tsv", "w") as f:
    f.write("# file\targuments (@good: good.json, @NAME: a corpus file)\texit code\tmessage fragment\n")
    for c in cases:
        f.write("\t".join(str(x) for x in c) + "\n")
print(f"{len(cases)} cases")
