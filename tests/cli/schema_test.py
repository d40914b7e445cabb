#!/usr/bin/env python3
"""Checks that the JSON Schemas in docs/schemas accept what inbetween reads and
writes: the bundled samples, their scenes, and frames the binary writes."""
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema

binary, source = sys.argv[1], pathlib.Path(sys.argv[2])
schemas = {name: json.loads((source / "docs/schemas" / f"{name}.schema.json").read_text())
           for name in ("drawing", "scene", "lattice")}
checked = 0
failed = 0


def check(kind, path):
    global checked, failed
    doc = json.loads(pathlib.Path(path).read_text())
    try:
        jsonschema.validate(doc, schemas[kind])
        checked += 1
    except jsonschema.ValidationError as e:
        failed += 1
        print(f"FAILED: {path}: {e.message}", file=sys.stderr)


for sample in sorted((source / "samples").glob("*/")):
    for f in sorted(sample.glob("*.json")):
        if f.name == "bounds.json":  # the regression suite's own file
            continue
        doc = json.loads(f.read_text())
        kind = {"inbetween-scene": "scene", "inbetween-lattice": "lattice"}.get(doc.get("format"), "drawing")
        check(kind, f)

with tempfile.TemporaryDirectory() as out:
    keys = sorted(str(p) for p in (source / "samples/01_style").glob("key*.json"))
    subprocess.run([binary, *keys, "-n", "2", "-o", out, "--format", "json"], check=True)
    for f in sorted(pathlib.Path(out).glob("*.json")):
        check("drawing", f)

# A schema that accepts everything would prove nothing: it must reject a typo.
try:
    jsonschema.validate({"format": "inbetween-drawing", "version": 1, "canvas": {"width": 1, "height": 1},
                         "layers": [], "colour": 1}, schemas["drawing"])
    failed += 1
    print("FAILED: drawing schema accepted an unknown key", file=sys.stderr)
except jsonschema.ValidationError:
    checked += 1

print(f"{checked} passed, {failed} failed")
sys.exit(1 if failed else 0)
