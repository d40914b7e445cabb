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
# A transform that does not parse is ignored, with a warning (as browsers do).
case("svg_bad_transform.svg", SVG.replace("<path", '<path transform="rotate(nan)"'), 0, "")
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
case("scene_batched_share.json", scene(parameters={"selection": "batched", "coverage": "share"}), 3,
     "/parameters/coverage", partner=False)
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
SQUARE = [[0, 0], [200, 0], [200, 200], [0, 200]]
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
# Stroke visibility thresholds (key 1 = stroke 0, point 1 in Frite's Cantor pairing).
FRITE_VISIBILITY = '</strokes><strokevisibility size="1">{}</strokevisibility></vectorkeyframe>'
for name, text, fragment in [("frite_visibility_nan.xml", "1 nan", "not a number"),
                             ("frite_visibility_high.xml", "1 1.5", "outside [-2, 1]"),
                             ("frite_visibility_low.xml", "1 -7", "outside [-2, 1]"),
                             ("frite_visibility_odd.xml", "1 0.5 2", "pairs"),
                             ("frite_visibility_key.xml", "-1 0.5", "not an integer")]:
    case(name, FRITE.replace("</strokes></vectorkeyframe>", FRITE_VISIBILITY.format(text), 1), 3, fragment,
         partner=False)
case("frite_visibility_ok.xml", FRITE.replace("</strokes></vectorkeyframe>", FRITE_VISIBILITY.format("1 0.5 4 -0.5"), 1),
     0, "", partner=False)
# Motion paths (<trajs>) on a group with a one-quad lattice.
NO_QUAD = 2147483647
def frite_corner(key, x, y, slot):
    slots = " ".join(f'quadKey_{k}="{0 if k == slot else NO_QUAD}"' for k in range(4))
    return (f'<corner key="{key}" coord_REF_POS_x="{x}" coord_REF_POS_y="{y}" coord_TARGET_POS_x="{x + 10}" '
            f'coord_TARGET_POS_y="{y}" {slots}/>')
FRITE_LATTICE_GROUP = ('<postgroups size="1"><group id="0"><strokes><stroke id="0">0 2</stroke></strokes>'
                       '<lattice cellSize="100" nbCols="1" nbRows="1"><quad key="0"/>' +
                       frite_corner(0, -50, -50, 2) + frite_corner(1, 50, -50, 3) + frite_corner(2, 50, 50, 0) +
                       frite_corner(3, -50, 50, 1) + '</lattice></group></postgroups>')
def frite_traj(tid=1, quad=0, group=0, bezier="0 0 3 -10 7 -10 10 0", parent=None):
    p = f' parentId="{parent}"' if parent is not None else ""
    return (f'<traj id="{tid}" hardConstraint="1" groupID="{group}" quadKey="{quad}" u="0.5" v="0.5"{p}>'
            f'<bezier2D>{bezier}</bezier2D><localOffset><interp_points size="2">0 0 1 0</interp_points>'
            '</localOffset></traj>')
def frite_with_trajs(*trajs):
    return FRITE.replace("</strokes></vectorkeyframe>", "</strokes>" + FRITE_LATTICE_GROUP + "<trajs>" + "".join(trajs) +
                         "</trajs></vectorkeyframe>", 1)
case("frite_traj_ok.xml", frite_with_trajs(frite_traj()), 0, "", partner=False)
case("frite_traj_quad.xml", frite_with_trajs(frite_traj(quad=7)), 3, "quad 7 is not in group 0", partner=False)
case("frite_traj_group.xml", frite_with_trajs(frite_traj(group=5)), 3, "group 5 has no lattice", partner=False)
case("frite_traj_nan.xml", frite_with_trajs(frite_traj(bezier="0 0 nan -10 7 -10 10 0")), 3, "not a number",
     partner=False)
case("frite_traj_short.xml", frite_with_trajs(frite_traj(bezier="0 0 3 -10 7 -10")), 3, "4 control points",
     partner=False)
case("frite_traj_cycle.xml", frite_with_trajs(frite_traj(1, parent=2), frite_traj(2, parent=1)), 3,
     "cycle of parents", partner=False)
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
    ("cli_batched_budget", "--selection batched --budget balanced", 2, "--budget balanced"),
    ("cli_limit_frames", "-n 100000", 5, "--limit frames=N"),
    ("cli_limit_strokes", "--limit strokes-per-key=0", 2, "--limit"),
    ("cli_limit_points", "--limit points-per-stroke=2", 5, "points-per-stroke"),
    ("cli_limit_candidates", "--limit candidate-points-per-key=10", 5, "candidate-points-per-key"),
    ("cli_limit_lattice", "--lattice @lattice_ok.json --limit lattice-quads=0", 2, "--limit"),
]:
    cases.append(("good.json", "@good " + args, code, fragment))
# Recorded later (each with the issue that found it).
lattice_case("lattice_repeated_vertex.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": SQUARE, "second": SQUARE, "quads": [[0, 1, 1, 3]]}]}, 3,
    "/units/0/quads/0: on the first key uses vertex 1 twice")
lattice_case("lattice_bow_tie.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": SQUARE, "second": SQUARE, "quads": [[0, 1, 3, 2]]}]}, 3, "bow-tie")
lattice_case("lattice_turned_over.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": SQUARE, "second": SQUARE, "quads": [[0, 3, 2, 1]]}]}, 3, "turned over")
LINE4 = [[0, 0], [200, 0], [400, 0], [600, 0]]
lattice_case("lattice_no_area.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": LINE4, "second": LINE4, "quads": [[0, 1, 2, 3]]}]}, 3, "has no area")
lattice_case("lattice_no_quads.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": SQUARE, "second": SQUARE, "quads": []}]}, 3, "/units/0/quads: a unit needs at least one quad")
PATH_UNIT = {"first": SQUARE, "second": SQUARE, "quads": [[0, 1, 2, 3]]}
for name, path, fragment in [
        ("lattice_path_quad.json", {"quad": 3, "u": 0.5, "v": 0.5, "bezier": [[0, 0], [1, 1], [2, 2], [3, 3]]},
         "/units/0/paths/0/quad"),
        ("lattice_path_uv.json", {"quad": 0, "u": 1.5, "v": 0.5, "bezier": [[0, 0], [1, 1], [2, 2], [3, 3]]},
         "/units/0/paths/0/u"),
        ("lattice_path_bezier.json", {"quad": 0, "u": 0.5, "v": 0.5, "bezier": [[0, 0], [1, 1]]},
         "expected 4 control points"),
        ("lattice_path_offset.json", {"quad": 0, "u": 0.5, "v": 0.5, "bezier": [[0, 0], [1, 1], [2, 2], [3, 3]],
                                      "offset": [[0.5, 0], [0.2, 0]]}, "rising t")]:
    lattice_case(name, {"format": "inbetween-lattice", "version": 1, "units": [dict(PATH_UNIT, paths=[path])]}, 3,
                 fragment)
lattice_case("lattice_no_units.json", {"format": "inbetween-lattice", "version": 1, "units": []}, 3,
             "/units: has no units")
lattice_case("lattice_no_vertices.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"first": [], "second": [], "quads": []}]}, 3, "/units/0/quads")
case("json_id_2_31.json", json.dumps(drawing([{"id": 2147483648, "points": [[1, 1], [5, 5]]}])), 3,
     "/layers/0/strokes/0/id")
case("json_id_wraps.json", json.dumps(drawing([{"id": 4294967296, "points": [[1, 1], [5, 5]]},
                                               {"id": 0, "points": [[2, 2], [6, 6]]}])), 3, "/layers/0/strokes/0/id")
case("json_long_strokes_registration.json", json.dumps(drawing([{"points": [[0, 0], [9e6, 0]]},
                                                                {"points": [[0, 10], [9e6, 10]]}])), 5,
     "points-per-stroke")
case("scap_far.scap", "#100 100\n{\n1e12 2 0.5\n3 4 0.5\n}", 3, "1e7")
case("scap_nan.scap", "#100 100\n{\n\t#0 0\n\t1 2 nan\n}", 3, "scap_nan.scap:4: expected a point")
case("scap_no_canvas.scap", "#0 100", 3, "scap_no_canvas.scap:1")
case("scap_unclosed.scap", "#100 100\n{\n\t#0 0\n\t1 2 0.5\n\t3 4 0.5\n", 3, "not closed")
case("scap_text_after_brace.scap", "#100 100\n{\n\t#0\t0\n\t10 10 1\n\t20 20 1\n}junk", 3,
     'scap_text_after_brace.scap:6: expected "}" alone')
case("svg_filled_region.svg", '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">\n'
     '<rect x="10" y="10" width="60" height="60" fill="#333" stroke="none"/></svg>', 0, "")
USES = "".join(f'<g id="l{k}">' + f'<use href="#l{k - 1}"/>' * 10 + "</g>" for k in range(1, 7))
case("svg_use_bomb.svg", '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><defs>'
     '<path id="l0" d="M0 0 L1 1"/>' + USES + '</defs><use href="#l6"/></svg>', 3, "drawn through <use>")
(here / "lattice_ok.json").write_text(json.dumps(LATTICE))
cases.append(("good.json", "@good --lattice @lattice_ok.json --limit lattice-quads=1", 0, ""))
# Robustness II (issue 26): subcommands, farm options, units, outlines,
# limits, stdout. A file named "SUBCOMMAND:file" runs that subcommand.
def key_file(name, text):
    (here / name).write_text(text)


# .scap sketches.
case("scap_letters.scap", "#100 100\n{\n\t#0 0\n\t1 2 x\n}", 3, "scap_letters.scap:4")
case("scap_negative_canvas.scap", "#-100 100\n{\n\t#0 0\n\t1 2 0.5\n}", 3, "scap_negative_canvas.scap:1")
case("scap_negative_pressure.scap", "#100 100\n{\n\t#0 0\n\t1 2 -0.5\n\t3 4 0.5\n}", 3, "pressure")
case("scap_brace_only.scap", "#100 100\n}", 3, "scap_brace_only.scap:2")
case("scap_empty.scap", "", 3, "scap_empty.scap")
# convert: formats, overwriting, unwritable targets.
cases.append(("convert:good.json", "@out/x.pdf", 2, ".pdf"))
cases.append(("convert:good.json", "@good", 2, "is the input"))
cases.append(("convert:json_truncated.json", "@out/x.svg", 3, "malformed JSON"))
cases.append(("convert:good.json", "@good/x.svg", 4, "x.svg"))
cases.append(("convert:frite_ok.xml", "@frite_ok.xml", 4, "cannot create folder"))
# register: keys that cannot be fitted, limits, overwriting.
key_file("register_one_point.json", json.dumps(drawing([{"points": [[5, 5]]}])))
key_file("register_two_layers.json", json.dumps({"format": "inbetween-drawing", "version": 1,
                                                "canvas": {"width": 100, "height": 100},
                                                "layers": [{"name": "a", "strokes": [LINE]},
                                                           {"name": "b", "strokes": [LINE]}]}))
ZIGZAG = [[500 + (9e6 if i % 2 else -9e6), 500 + i] for i in range(40)]
key_file("register_zigzag.json", json.dumps(drawing([{"points": ZIGZAG}], width=1000, height=1000)))
SWEEP = [[100 + (i % 2) * 900, 100 + 2 * i] for i in range(400)]
key_file("register_sweep.json", json.dumps(drawing([{"points": SWEEP}], width=1200, height=1200)))
key_file("register_sweep_moved.json", json.dumps(drawing([{"points": [[1.1 * x + 60, 1.2 * y + 40] for x, y in SWEEP]}],
                                                         width=1200, height=1200)))
cases.append(("register:register_one_point.json", "@good", 3, "one point"))
cases.append(("register:register_two_layers.json", "@good", 2, "--layer"))
cases.append(("register:register_two_layers.json", "@good --layer c", 2, 'no layer "c"'))
cases.append(("register:register_zigzag.json", "@good", 5, "points-per-stroke"))
cases.append(("register:register_sweep.json", "@register_sweep_moved.json --limit lattice-quads=1000", 5,
              "lattice-quads"))
cases.append(("register_sweep.json", "@register_sweep_moved.json -n 2 --limit lattice-quads=1000", 5,
              "the registration lattice's quad count"))
cases.append(("register:json_truncated.json", "@good", 3, "malformed JSON"))
# plan, --interval and --frames.
cases.append(("plan:good.json", "@good --interval 0", 0, ""))
cases.append(("good.json", "@good --interval 1", 2, "--interval 1"))
cases.append(("good.json", "@good --interval -2", 2, "--interval"))
cases.append(("good.json", "@good --frames 10-x", 2, "--frames"))
cases.append(("plan:good.json", "@missing_key.json", 3, "missing_key.json"))  # plan parses no drawing
cases.append(("good.json", "@good --frames 500-600", 0, ""))
# evaluate: its files never replace an input.
cases.append(("evaluate:good.json", "@good --plot @good", 2, "overwrite the input"))
cases.append(("evaluate:good.json", "@good --csv @good", 2, "overwrite the input"))
cases.append(("evaluate:good.json", "@good --strategies 1,x,3", 2, "--strategies"))
cases.append(("evaluate:good.json", "", 2, ""))
# SVG units and outlines.
case("svg_unknown_unit.svg", SVG.replace('width="100"', 'width="100furlongs"'), 3, "width")
case("svg_negative_width.svg", SVG.replace('width="100"', 'width="-5mm"'), 3, "width")
case("svg_zero_viewbox.svg", SVG.replace('width="100" height="100"', 'viewBox="0 0 0 0"'), 3, "viewBox")
case("svg_huge_unit.svg", SVG.replace('width="100" height="100"', 'width="1e6in" height="1in"'), 3, "canvas")
case("svg_far_cubics.svg", SVG.replace("<path", "".join(
    f'<path d="M {10 + i % 80} {10 + i // 20} C 1e7 -1e7 -1e7 1e7 {20 + i % 80} {20 + i // 20}"/>'
    for i in range(1000)) + "<path"), 5, "points-per-stroke")
case("svg_outline_nan.svg", '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
     '<path d="M 10 10 L 60 10 L 60 nan Z" fill="#000" stroke="none"/></svg>', 0, "")
# Limits.
cases.append(("good.json", "@good --limit grid-cells=10", 5, "grid-cells"))
cases.append(("good.json", "@good --limit no-such-limit=3", 2, "no-such-limit"))
cases.append(("good.json", "@good --limit frames", 2, "--limit frames"))
# Output onto a closed or full stdout.
cases.append(("good.json", "@good --metrics - >full", 4, "stdout"))
cases.append(("good.json", "@good --metrics - >closed", 4, "stdout"))
cases.append(("plan:good.json", "@good >full", 4, "stdout"))
cases.append(("plan:good.json", "@good >closed", 4, "stdout"))
# A scene's output folder stays inside the scene's folder.
case("scene_directory_up.json", scene(output={"directory": "../elsewhere"}), 3, "/output/directory",
     args="@no-o", partner=False)
case("scene_directory_absolute.json", scene(output={"directory": "/tmp/inbetween-elsewhere"}), 3,
     "/output/directory", args="@no-o", partner=False)
# Lattices whose quads are absurdly uneven (bucket counts that would overflow).
UNEVEN = [[0, 0], [1e-4, 0], [1e-4, 1e-4], [0, 1e-4], [0, 0], [1e6, 0], [1e6, 1e6], [0, 1e6]]
lattice_case("lattice_uneven.json", {"format": "inbetween-lattice", "version": 1, "units": [
    {"cell": 1e-3, "first": UNEVEN, "second": UNEVEN, "quads": [[0, 1, 2, 3], [4, 5, 6, 7]]}]}, 0, "")
FRITE_GROUP = ('<postgroups size="1"><group type="1" id="0" size="1"><strokes>0 0 2</strokes>'
               '<lattice cellSize="16" nbCols="99999999999999999999" nbRows="99999999999999999999">'
               '<quad key="99999999999999999999"/></lattice></group></postgroups>')
case("frite_quad_key_overflow.xml", FRITE.replace("</strokes></vectorkeyframe>", "</strokes>" + FRITE_GROUP +
                                                  "</vectorkeyframe>", 1), 3, "key", partner=False)
# Output errors raised while the staged files are rolled back: the message is
# the file and the system's reason, never freed memory (issue 42; the corpus
# also runs under ASan, tests/sanitizer/run.sh).
cases.append(("good.json", "@good -n 1 --name " + "a" * 300, 4, "_0000.svg: cannot write: File name too long"))
cases.append(("good.json", "@good -n 1 --name " + "a" * 250, 4, "a_0000.svg: cannot write: File name too long"))
cases.append(("good.json", "@good -n 1 --metrics /dev/full", 4, "/dev/full: cannot write: No space left on device"))
# Silent accepts no more: an empty --format item.
cases.append(("good.json", "@good --format svg,,png", 2, "an empty item"))
cases.append(("good.json", "@good --format svg,", 2, "an empty item"))
cases.append(("/dev/zero", "@good", 3, "input limit"))
cases.append(("missing_file.json", "@good", 3, "missing_file.json"))
cases.append((".", "@good", 3, "directory"))
# Pipeline conventions (issue 39): frame lists, offsets, patterns, logs and reruns.
cases.append(("good.json", "@good --frames 1-3,2-4", 2, "overlap"))
cases.append(("good.json", "@good --frames 1-5x0", 2, "a step >= 1"))
cases.append(("good.json", "@good --frames 5-2", 2, "the range is empty"))
cases.append(("good.json", "@good --frames ,", 2, "expected a frame number"))
cases.append(("good.json", "@good --frames 1-x", 2, "last frame"))
cases.append(("good.json", "@good --frames 99999999999999999999", 2, "expected a frame number"))
cases.append(("good.json", "@good --frames 1x2", 2, "a step needs a range"))
cases.append(("good.json", "@good --frames 0-100000x7,3", 2, "overlap"))
cases.append(("good.json", "@good --frames 0-24x5,30", 0, ""))
cases.append(("good.json", "@good --frame-offset -5", 2, "--frame-offset"))
cases.append(("good.json", "@good --frame-offset 1e99", 2, "--frame-offset"))
cases.append(("good.json", "@good --frame-offset 99999999 --frames 99999999-", 0, ""))
cases.append(("good.json", "@good @no-o -o @out/a##b##.svg", 2, "two frame numbers"))
cases.append(("good.json", "@good @no-o -o @out/f.####.exr", 2, "not .exr"))
cases.append(("good.json", "@good @no-o -o @out/f.####.svg --name x", 2, "a pattern already"))
cases.append(("good.json", "@good @no-o -o @out/f.####.png --format svg", 0, ""))
cases.append(("good.json", "@good --log xml", 2, "--log"))
cases.append(("good.json", "@good --changed-only --frames 1-2", 2, "--changed-only"))
cases.append(("good.json", "@good --changed-only --interval 0", 2, "--changed-only"))
cases.append(("good.json", "@good --changed-only --sheet", 2, "need every frame"))
cases.append(("good.json", "@good --changed-only --metrics @out/m.csv", 2, "need every frame"))
case("scene_bad_pattern.json", scene(output={"pattern": "f.#.@.svg"}), 3, "/output/pattern", partner=False)
case("scene_pattern_and_name.json", scene(output={"pattern": "f.####.svg", "name": "f"}), 3, "/output/pattern",
     partner=False)
case("scene_pattern_format.json", scene(output={"pattern": "f.%04d.gif"}), 3, "/output/pattern", partner=False)
case("scene_pattern_slash.json", scene(output={"pattern": "a/f.####.svg"}), 3, "/output/pattern", partner=False)
# A lattice folded on either key is refused, naming the quad, unless the unit
# declares the second key's fold in "folds" (as convert does for a Frite
# author's lattice). (A second quad beside the ink, turned over on the second key.)
GRID2 = [[0, 0], [100, 0], [200, 0], [0, 100], [100, 100], [200, 100]]
FOLDED2 = {"cell": 32, "quads": [[0, 1, 4, 3], [1, 2, 5, 4]], "first": GRID2,
           "second": GRID2[:2] + [[40, 0]] + GRID2[3:5] + [[40, 100]]}
lattice_case("lattice_second_folded.json", {"format": "inbetween-lattice", "version": 1, "units": [FOLDED2]}, 3,
             "/units/0/quads/1: on the second key is turned over")
lattice_case("lattice_second_folded_declared.json", {"format": "inbetween-lattice", "version": 1, "units": [
    dict(FOLDED2, folds=[1])]}, 0, "")
lattice_case("lattice_folds_not_folded.json", {"format": "inbetween-lattice", "version": 1, "units": [
    dict(FOLDED2, folds=[0, 1])]}, 3, "/units/0/folds/0: quad 0 is not folded")
lattice_case("lattice_folds_no_quad.json", {"format": "inbetween-lattice", "version": 1, "units": [
    dict(FOLDED2, folds=[7])]}, 3, "/units/0/folds/0")
# What nlohmann forgives, refused with where it is: a repeated key (nlohmann
# keeps the last value) and a NUL byte (nlohmann ends the text there).
REPEATED = GOOD.replace('"version": 1', '"version": 1, "version": 1')
case("json_repeated_key.json", REPEATED, 3, f'json_repeated_key.json:1:{REPEATED.rfind(chr(34) + "version") + 1}: '
     'key "version" repeated in the object at /')
case("json_repeated_stroke_key.json", GOOD.replace('"points"', '"points": [], "points"'), 3,
     'key "points" repeated in the object at /layers/0/strokes/0')
case("json_nul_after.json", GOOD + "\0trailing", 3, f"json_nul_after.json:1:{len(GOOD) + 1}: malformed JSON: a NUL byte")
case("json_nul_inside.json", GOOD.replace('"points"', '"poi\0nts"'), 3, "control character U+0000")
case("scene_repeated_key.json", scene(seed=1).replace('"seed": 1', '"seed": 1, "seed": 2'), 3, 'key "seed" repeated',
     partner=False)
lattice_case("lattice_repeated_key.json", json.dumps(LATTICE).replace('"cell": 32', '"cell": 32, "cell": 16'), 3,
             'key "cell" repeated in the object at /units/0')
bad = json.loads(json.dumps(LATTICE))
bad["units"][0]["first"] = [[0, 0], [100, 0], [0, 100], [100, 100]]
lattice_case("lattice_first_folded.json", bad, 3, "on the first key is a bow-tie")
cases.append(("register:good.json", "@good @no-o -o -", 0, ""))

with open(here / "cases.tsv", "w") as f:
    f.write("# file\targuments (@good: good.json, @NAME: a corpus file)\texit code\tmessage fragment\n")
    for c in cases:
        f.write("\t".join(str(x) for x in c) + "\n")
print(f"{len(cases)} cases")
