#!/usr/bin/env python3
"""Draws `inbetween_bench --scaling` output as an SVG plot (log-log): ms per
frame against canvas width and against key strokes, the total and each
stage that reaches 10% of the total somewhere.

  inbetween_bench --scaling --reps 3 > scaling.txt
  scaling_plot.py scaling.txt docs/performance_scaling.svg
"""
import math
import sys

COLOURS = ["#000000", "#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"]


def parse(path):
    tables, table = [], None
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("-- "):
            table = {"title": line.strip("- ").split(":")[0], "rows": {}}
            tables.append(table)
        elif table is not None and len(line) > 40 and line[40:].strip():
            label, cells = line[:40].strip(), line[40:].split()
            if label == "workload":
                continue
            try:
                table["rows"][label] = [float(c) for c in cells]
            except ValueError:
                pass
    return tables


def panel(table, x_label, xs, x0, width, height):
    rows = table["rows"]
    total = rows["Total (per frame)"]
    series = [("total", total)] + [
        (k, v) for k, v in rows.items()
        if not k.startswith("#") and k != "Total (per frame)" and any(a >= 0.1 * t for a, t in zip(v, total))
    ]
    ys = [y for _, v in series for y in v if y > 0]
    lx0, lx1 = math.log10(min(xs)), math.log10(max(xs))
    ly0, ly1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    left, top, w, h = x0 + 60, 40, width - 80, height - 150
    def px(x):
        return left + (math.log10(x) - lx0) / (lx1 - lx0) * w
    def py(y):
        return top + h - (math.log10(y) - ly0) / (ly1 - ly0) * h
    out = [f'<text x="{left + w / 2}" y="22" text-anchor="middle" font-size="14">{table["title"]}</text>',
           f'<rect x="{left}" y="{top}" width="{w}" height="{h}" fill="none" stroke="#888"/>']
    for e in range(ly0, ly1 + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{left + w}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end" font-size="11">{10 ** e:g}</text>')
    for x in xs:
        out.append(f'<text x="{px(x):.1f}" y="{top + h + 16}" text-anchor="middle" font-size="11">{x:g}</text>')
    out.append(f'<text x="{left + w / 2}" y="{top + h + 34}" text-anchor="middle" font-size="12">{x_label}</text>')
    out.append(f'<text x="{x0 + 14}" y="{top + h / 2}" font-size="12" transform="rotate(-90 {x0 + 14} {top + h / 2})" '
               'text-anchor="middle">ms per frame</text>')
    for i, (name, v) in enumerate(series):
        colour = COLOURS[i % len(COLOURS)]
        pts = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in zip(xs, v) if y > 0)
        sw = 2.5 if name == "total" else 1.5
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="{sw}"/>')
        ly = top + h + 52 + 14 * (i // 2)
        lx = left + (i % 2) * w / 2
        out.append(f'<line x1="{lx}" y1="{ly - 4}" x2="{lx + 18}" y2="{ly - 4}" stroke="{colour}" stroke-width="{sw}"/>')
        out.append(f'<text x="{lx + 24}" y="{ly}" font-size="11">{name}</text>')
    return out


def main():
    tables = parse(sys.argv[1])
    canvas = tables[0]
    strokes = tables[1]
    width, height = 520, 470
    body = panel(canvas, "canvas width, px", [512, 1024, 2048, 4096], 0, width, height)
    body += panel(strokes, "key strokes (both keys)", strokes["rows"]["# key strokes (both keys)"], width, width, height)
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * width}" height="{height}" '
           f'font-family="sans-serif"><rect width="100%" height="100%" fill="white"/>' + "".join(body) + "</svg>\n")
    open(sys.argv[2], "w").write(svg)


if __name__ == "__main__":
    main()
