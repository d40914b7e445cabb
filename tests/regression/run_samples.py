#!/usr/bin/env python3
"""Regression suite over the bundled samples, through `inbetween check`
(docs/check.md) as a studio's CI would run it: per sample, the frames named in
samples/NN/golden/ (a selection: --partial) and the whole metrics report must
match, and the sample's bounds (samples/NN/bounds.json) hold; in GL builds one
frame's PNG at half size must match samples/NN/golden_png/ within the pixel
tolerance. Each check's JUnit report and review page go to BUILD/regression/NN/
(index.html shows a differing frame beside its golden).

INBETWEEN_UPDATE_GOLDENS=1 rewrites the goldens (check --update --partial:
the same selection, this build's bytes) instead of comparing.

Usage: run_samples.py INBETWEEN SOURCE_DIR BUILD_DIR [SAMPLE...]
"""
import os
import pathlib
import subprocess
import sys

binary, source, build = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
only = set(sys.argv[4:])
update = os.environ.get("INBETWEEN_UPDATE_GOLDENS") == "1"
passed = failed = 0


def check(name, args, may_lack_gl=False):
    """One `inbetween check`; its summary and what differs are printed on
    failure. With may_lack_gl, a build or machine without a GL driver (a
    usage error, exit 2, naming GL) skips it."""
    global passed, failed
    run = subprocess.run([binary, "check"] + args + (["--update"] if update else []), capture_output=True, text=True)
    if may_lack_gl and run.returncode == 2 and "GL" in run.stderr:
        print(f"{name}: skipped: {run.stderr.strip()}")
        return
    if run.returncode == 0:
        passed += 1
        print(f"{name}: {run.stdout.strip()}")
    else:
        failed += 1
        print(f"FAILED: {name} (exit {run.returncode}): {run.stdout.strip()}\n{run.stderr.strip()}", file=sys.stderr)


for sample in sorted(p for p in (source / "samples").iterdir() if (p / "scene.json").is_file()):
    if only and sample.name not in only:
        continue
    out = build / "regression" / sample.name
    scene = str(sample / "scene.json")
    check(f"{sample.name} frames", [scene, "--golden", str(sample / "golden"), "--partial", "--format", "svg",
                                    "--threads", "2", "--report", str(out)] +
          ([] if update else ["--bounds", str(sample / "bounds.json")]))
    pngs = sorted((sample / "golden_png").glob("frame_*.png"))
    if not pngs:
        continue
    frame = str(int(pngs[0].stem.split("_")[1]))
    check(f"{sample.name} PNG", [scene, "--golden", str(sample / "golden_png"), "--format", "png", "--scale", "0.5",
                                 "--frames", frame, "--report", str(out / "png")], may_lack_gl=True)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
