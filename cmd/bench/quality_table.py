#!/usr/bin/env python3
"""The "as good" table of docs/performance.md: frame quality of one or two
inbetween builds over several seeds, on every sample and Frite document.

For each input and seed it runs `inbetween INPUT --seed S --metrics CSV` and
reduces the inbetween rows to one figure per measure (a mean or an extreme
over the frames). A build's spread is the range of a measure over the seeds.
With two builds (--before, --after) a row is flagged when the after build's
mean over the seeds is worse than every before seed by more than the before
spread's half-width, in the measure's bad direction (docs/performance.md).

  quality_table.py --after build/inbetween [--before OLD] [--seeds 5]
                   [--samples samples] [--frite ../shared/data/frite]
                   [--csv FILE] [-- EXTRA ARGS FOR BOTH]
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile

# (name, how the frames reduce, the good direction: +1 higher, -1 lower, 0 toward 1)
MEASURES = [
    ("key_coverage mean", "key_coverage", "mean", +1),
    ("key_coverage min", "key_coverage", "min", +1),
    ("part_coverage min", "part_coverage_min", "min", +1),
    ("median length / keys'", "median_ratio", "mean", 0),
    ("E_d mean", "E_d", "mean", -1),
    ("E_d max", "E_d", "max", -1),
    ("E_f mean", "E_f", "mean", -1),
    ("ink_ratio |1-x| max", "ink_dev", "max", -1),
    ("ink_distance mean", "ink_distance", "mean", -1),
    ("looseness mean", "looseness", "mean", -1),
]

FRITE = [
    ("walk", "richards-williams-front-walk/animated.xml"),
    ("floursack", "floursack/animated.xml"),
    ("cacarosa", "cacarosa/animated.xml"),
    ("munchzoom", "munchzoom/animated.xml"),
    ("hand", "hand/animated.xml"),
    ("spiral", "spiral/spiral.xml"),
    ("growing-roots", "growing-roots/growing_roots.xml"),
    ("lukas", "study/Lukas/animated.xml"),
]


def inputs(samples, frite):
    found = []
    for name in sorted(os.listdir(samples)):
        scene = os.path.join(samples, name, "scene.json")
        if os.path.isfile(scene):
            found.append((name, [scene]))
    for name, rel in FRITE:
        path = os.path.join(frite, rel)
        if os.path.isfile(path):
            found.append((name, [path]))
    return found


def frame_values(rows):
    values = {}
    for r in rows:
        if r["kind"] != "inbetween":
            continue
        v = {k: float(r[k]) for k in ("key_coverage", "E_d", "E_f", "ink_distance", "looseness") if r.get(k)}
        if r.get("part_coverage_min"):
            v["part_coverage_min"] = float(r["part_coverage_min"])
        if r.get("key_median_length") and float(r["key_median_length"]) > 0:
            v["median_ratio"] = float(r["median_length"]) / float(r["key_median_length"])
        if r.get("ink_ratio"):
            v["ink_dev"] = abs(float(r["ink_ratio"]) - 1)
        for k, x in v.items():
            values.setdefault(k, []).append(x)
    return values


def reduce(values, column, how):
    xs = values.get(column, [])
    if not xs:
        return float("nan")
    return {"mean": statistics.fmean, "min": min, "max": max}[how](xs)


def run(binary, args, seed, extra):
    with tempfile.TemporaryDirectory() as tmp:
        metrics = os.path.join(tmp, "m.csv")
        cmd = [binary, *args, "--seed", str(seed), "--metrics", metrics, "-o", os.path.join(tmp, "o"), "-q", *extra]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"quality_table: {' '.join(cmd)} failed: {done.stderr.strip()}")
        with open(metrics, newline="") as f:
            return frame_values(list(csv.DictReader(f)))


def measure(binary, args, seeds, extra):
    per_seed = [run(binary, args, s, extra) for s in seeds]
    return {m[0]: [reduce(v, m[1], m[2]) for v in per_seed] for m in MEASURES}


def worse(after, before, direction):
    """After's mean outside before's seeds, on the bad side, by more than half the spread."""
    lo, hi = min(before), max(before)
    slack = 0.5 * (hi - lo)
    a = statistics.fmean(after)
    if direction > 0:
        return a < lo - slack
    if direction < 0:
        return a > hi + slack
    dev = [abs(x - 1) for x in before]
    return abs(a - 1) > max(dev) + 0.5 * (max(dev) - min(dev))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--after", required=True)
    p.add_argument("--before")
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--samples", default=os.path.join(root, "samples"))
    p.add_argument("--frite", default=os.path.join(root, "..", "shared", "data", "frite"))
    p.add_argument("--only", help="comma-separated input names")
    p.add_argument("--csv")
    p.add_argument("extra", nargs="*")
    a = p.parse_args()
    seeds = list(range(1, a.seeds + 1))
    selected = inputs(a.samples, a.frite)
    if a.only:
        selected = [t for t in selected if t[0] in a.only.split(",")]
    out = csv.writer(open(a.csv, "w", newline="")) if a.csv else None
    if out:
        out.writerow(["input", "measure", "before_min", "before_max", "after_min", "after_max", "flag"])
    flagged = 0
    print(f"{'input':16} {'measure':24} {'before (seeds)':>21} {'after (seeds)':>21}")
    for name, args in selected:
        after = measure(a.after, args, seeds, a.extra)
        before = measure(a.before, args, seeds, a.extra) if a.before else None
        for label, _, _, direction in MEASURES:
            av = after[label]
            if all(x != x for x in av):  # NaN: no such column, or no inbetween
                continue
            line = f"{name:16} {label:24} "
            flag = ""
            if before and all(x != x for x in before[label]):  # a build without the column
                line += f"{'(not measured)':>21} "
            elif before:
                bv = before[label]
                line += f"{min(bv):10.4f}–{max(bv):<10.4f} "
                if worse(av, bv, direction):
                    flag = "WORSE"
                    flagged += 1
            else:
                line += f"{'':21} "
            line += f"{min(av):10.4f}–{max(av):<10.4f} {flag}"
            print(line, flush=True)
            if out:
                b = before[label] if before else [float("nan")]
                out.writerow([name, label, f"{min(b):.6g}", f"{max(b):.6g}", f"{min(av):.6g}", f"{max(av):.6g}", flag])
    if before:
        print(f"{flagged} rows worse than the before build's spread")
    return 1 if flagged else 0


if __name__ == "__main__":
    sys.exit(main())
