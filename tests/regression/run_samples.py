#!/usr/bin/env python3
"""Regression suite over the bundled samples, run through the CLI as a
pipeline would: outputs valid (every SVG parses, the metrics CSV has its
columns), the sample's bounds (samples/NN/bounds.json) met, and frames equal
to the committed goldens (samples/NN/golden/: SVG and CSV compared exactly;
one PNG at half size within a pixel tolerance, in GL builds).

INBETWEEN_UPDATE_GOLDENS=1 rewrites the goldens instead of comparing. A
mismatch leaves FILE.diff (a unified diff) or FILE.diff.png (the pixel
differences, amplified, in red) next to the run's outputs in BUILD/regression/NN/.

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
import struct
import zlib

binary, source, build = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
only = set(sys.argv[4:])
update = os.environ.get("INBETWEEN_UPDATE_GOLDENS") == "1"
HEADER = ("frame,layer,layer_name,kind,interval,t,strokes,length,L_star,E_f,E_p,E_s,E_m,E_d,key_coverage,median_length,"
          "key_median_length,ink_ratio,ink_distance,looseness,registration_mean,registration_p95").split(",")
passed = failed = 0
PNG_TOLERANCE = 16        # per channel
PNG_MAX_DIFFERENT = 0.002  # share of pixels allowed beyond the tolerance


def read_png(path):
    """8-bit RGB/RGBA non-interlaced PNG -> (width, height, channels, rows of bytes)."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, f"{path}: unsupported PNG"
            ch = 4 if ctype == 6 else 3
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * ch, [], bytearray(w * ch)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], (prev[i - ch] if i >= ch else 0)
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows


def write_png(path, w, h, rgb_rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rgb_rows)
    chunk = lambda k, b: struct.pack(">I", len(b)) + k + b + struct.pack(">I", zlib.crc32(k + b) & 0xffffffff)
    pathlib.Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                                   chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def compare_png(want, got, diff_path):
    """Share of pixels differing beyond the tolerance; writes an amplified diff image when any do."""
    w1, h1, c1, a = read_png(want)
    w2, h2, c2, b = read_png(got)
    if (w1, h1) != (w2, h2):
        return 1.0
    bad, diff_rows = 0, []
    for ra, rb in zip(a, b):
        row = bytearray(w1 * 3)
        for x in range(w1):
            d = max(abs(ra[x * c1 + k] - rb[x * c2 + k]) for k in range(3))
            bad += d > PNG_TOLERANCE
            row[x * 3:x * 3 + 3] = bytes((min(255, 4 * d), 0, 0))
        diff_rows.append(row)
    if bad:
        write_png(diff_path, w1, h1, diff_rows)
    return bad / (w1 * h1)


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
    keys = [r for r in rows if r["kind"] == "key"]
    rows = [r for r in rows if r["kind"] == "inbetween"]
    check(f"{sample.name}: CSV inbetween rows", len(rows) == bounds["inbetween_rows"], f"{len(rows)} != {bounds['inbetween_rows']}")
    check(f"{sample.name}: CSV key rows", len(keys) == bounds["key_rows"], f"{len(keys)} != {bounds['key_rows']}")
    worst = max(float(r["E_d"]) for r in rows)
    check(f"{sample.name}: E_d < {bounds['E_d_max']}", worst < bounds["E_d_max"], f"max {worst}")
    mean_f = sum(float(r["E_f"]) for r in rows) / len(rows)
    check(f"{sample.name}: mean E_f <= {bounds['E_f_mean_max']}", mean_f <= bounds["E_f_mean_max"], f"{mean_f}")
    least = min(float(r["key_coverage"]) for r in rows)
    check(f"{sample.name}: key coverage >= {bounds['key_coverage_min']}", least >= bounds["key_coverage_min"], f"min {least}")
    ink = [float(r["ink_ratio"]) for r in rows]
    lo, hi = bounds["ink_ratio_range"]
    check(f"{sample.name}: ink ratio in [{lo}, {hi}]", lo <= min(ink) and max(ink) <= hi, f"{min(ink)} to {max(ink)}")
    # A PNG of the middle golden frame, at half size (GL builds only).
    png_frame = bounds["golden_frames"][len(bounds["golden_frames"]) // 2]
    png_name = f"frame_{png_frame:04d}.png"
    png = subprocess.run([binary, str(sample / "scene.json"), "-o", str(out / "png"), "--format", "png", "--scale", "0.5",
                          "--frames", str(png_frame), "-q"], capture_output=True, text=True)
    have_png = png.returncode == 0
    if not have_png:
        print(f"{sample.name}: no PNG ({png.stderr.strip()}): PNG golden skipped")
    # Goldens: selected frames and the whole report.
    golden = sample / "golden"
    names = [f"frame_{n:04d}.svg" for n in bounds["golden_frames"]] + ["metrics.csv"]
    if update:
        golden.mkdir(exist_ok=True)
        for old in golden.iterdir():
            old.unlink()
        for n in names:
            shutil.copyfile(out / n, golden / n)
        if have_png:
            shutil.copyfile(out / "png" / png_name, golden / png_name)
        print(f"{sample.name}: goldens written ({len(names) + have_png} files)")
        continue
    if have_png and (golden / png_name).is_file():
        share = compare_png(golden / png_name, out / "png" / png_name, out / (png_name + ".diff.png"))
        check(f"{sample.name}: {png_name} within tolerance of its golden", share <= PNG_MAX_DIFFERENT,
              f"({100 * share:.2f}% of pixels differ; diff image {out / (png_name + '.diff.png')})")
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
