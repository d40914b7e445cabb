#!/usr/bin/env python3
"""Regression suite over the bundled samples, run through the CLI as a
pipeline would: outputs valid (every SVG parses, the metrics CSV has its
columns), the sample's bounds (samples/NN/bounds.json) met, and frames equal
to the committed goldens (samples/NN/golden/: SVG and CSV compared exactly).

INBETWEEN_UPDATE_GOLDENS=1 rewrites the goldens instead of comparing. A
mismatch leaves FILE.diff (a unified diff) next to the run's outputs in
BUILD/regression/NN/.

Usage: run_samples.py INBETWEEN SOURCE_DIR BUILD_DIR [SAMPLE...]
"""
import csv
import difflib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

binary, source, build = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
only = set(sys.argv[4:])
update = os.environ.get("INBETWEEN_UPDATE_GOLDENS") == "1"
HEADER = "frame,layer,layer_name,interval,t,strokes,length,L_star,E_f,E_p,E_s,E_m,E_d".split(",")
passed = failed = 0


def check(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print(f"FAILED: {name} {detail}", file=sys.stderr)


for sample in sorted(p for p in (source / "samples").iterdir() if (p / "scene.json").is_file()):
    if only and sample.name not in only:
        continue
    bounds = json.loads((sample / "bounds.json").read_text())
    out = build / "regression" / sample.name
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    cmd = [binary, str(sample / "scene.json"), "-o", str(out), "--format", "svg", "--metrics", str(out / "metrics.csv"),
           "--threads", "2", "-q"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    check(f"{sample.name}: exit code", run.returncode == 0, run.stderr.strip())
    if run.returncode != 0:
        continue
    svgs = sorted(out.glob("*.svg"))
    check(f"{sample.name}: frame count", len(svgs) == bounds["frames"], f"{len(svgs)} != {bounds['frames']}")
    for f in svgs:
        try:
            root = ET.parse(f).getroot()
            check(f"{sample.name}: {f.name} is SVG", root.tag.endswith("svg"))
        except ET.ParseError as e:
            check(f"{sample.name}: {f.name} parses", False, str(e))
    with open(out / "metrics.csv", newline="") as fh:
        reader = csv.DictReader(fh)
        check(f"{sample.name}: CSV columns", reader.fieldnames == HEADER, str(reader.fieldnames))
        rows = list(reader)
    check(f"{sample.name}: CSV rows", len(rows) == bounds["metric_rows"], f"{len(rows)} != {bounds['metric_rows']}")
    worst = max(float(r["E_d"]) for r in rows)
    check(f"{sample.name}: E_d < {bounds['E_d_max']}", worst < bounds["E_d_max"], f"max {worst}")
    if "E_f_mean_max" in bounds:
        mean_f = sum(float(r["E_f"]) for r in rows) / len(rows)
        check(f"{sample.name}: mean E_f <= {bounds['E_f_mean_max']}", mean_f <= bounds["E_f_mean_max"], f"{mean_f}")
    # Goldens: selected frames and the whole report.
    golden = sample / "golden"
    names = [f"frame_{n:04d}.svg" for n in bounds["golden_frames"]] + ["metrics.csv"]
    if update:
        golden.mkdir(exist_ok=True)
        for old in golden.iterdir():
            old.unlink()
        for n in names:
            shutil.copyfile(out / n, golden / n)
        print(f"{sample.name}: goldens written ({len(names)} files)")
        continue
    for n in names:
        want, got = golden / n, out / n
        if not want.is_file():
            check(f"{sample.name}: golden {n} exists (run with INBETWEEN_UPDATE_GOLDENS=1)", False)
            continue
        same = want.read_bytes() == got.read_bytes()
        if not same:
            diff = difflib.unified_diff(want.read_text().splitlines(True), got.read_text().splitlines(True),
                                        str(want), str(got), n=1)
            (out / (n + ".diff")).write_text("".join(diff))
        check(f"{sample.name}: {n} equals its golden", same, f"(diff in {out / (n + '.diff')})")

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
