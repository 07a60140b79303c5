#!/usr/bin/env python3
"""The object search's figure (docs/object-search.md): steps to the first detection, mean and
95% interval, per run and room family, as an SVG with no dependencies beyond Python.

    scripts/object-search-figure.py OUT.svg LABEL=RUN_DIR[,RUN_DIR...] ...

Each RUN_DIR is an `aif eval` run folder with the object unknown, or an `aif report` folder of
one run (its shards merged); its summary.json gives the
mean and ci95 of `steps_to_detection` for each family it ran (`families`). A label may name
several folders (say one per family); the rows keep the order of the arguments.
"""
import json
import sys
from pathlib import Path


def family_stats(run_dir):
    """{family: (mean, lo, hi, episodes, success rate)} of one run folder."""
    summary = json.loads((Path(run_dir) / "summary.json").read_text())
    if "groups" in summary:  # an `aif report` folder (shards merged): its one run
        (summary,) = summary["groups"]
    out = {}
    for family, block in summary["families"].items():
        m = block["metrics"]["steps_to_detection"]
        if m["mean"] is None:
            continue
        out[family] = (m["mean"], m["ci95"][0], m["ci95"][1], block["episodes"],
                       block["success_rate"]["value"])
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = Path(argv[1])
    rows = []  # (label, {family: stats})
    for arg in argv[2:]:
        label, _, dirs = arg.partition("=")
        stats = {}
        for d in dirs.split(","):
            stats.update(family_stats(d))
        rows.append((label, stats))
    families = []
    for _, stats in rows:
        families += [f for f in stats if f not in families]
    # One panel per family, a row per run: a dot at the mean, a bar over the 95% interval.
    row_h, label_w, panel_w, pad = 26, 190, 300, 36  # pad: room between panels for the tick labels
    head = 40
    height = head + row_h * len(rows) + 44
    width = label_w + len(families) * (panel_w + pad) + pad
    # Okabe-Ito, as every figure of aif: blue and sky blue, bluish green and orange (each agent
    # with the term on and off), vermillion, reddish purple, black.
    colours = ["#0072B2", "#56B4E9", "#009E73", "#E69F00", "#D55E00", "#CC79A7", "#000000"]
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    for r, (label, _) in enumerate(rows):
        y = head + r * row_h + row_h / 2
        svg.append(f'<text x="{label_w - 8}" y="{y + 4}" text-anchor="end">{label}</text>')
    for p, family in enumerate(families):
        x0 = label_w + pad + p * (panel_w + pad)
        # Each panel its own scale (a house's steps are several times a room's).
        hi = max(stats[family][2] for _, stats in rows if family in stats)
        tick = 250 if hi > 1000 else 100 if hi > 400 else 50
        top = tick * (int(hi) // tick + 1)
        sx = lambda v: x0 + panel_w * v / top  # noqa: E731
        svg.append(f'<text x="{x0 + panel_w / 2}" y="20" text-anchor="middle" font-weight="bold">'
                   f'{family}</text>')
        y_axis = head + row_h * len(rows)
        svg.append(f'<rect x="{x0}" y="{head}" width="{panel_w}" height="{y_axis - head}" '
                   f'fill="none" stroke="#999"/>')
        for t in range(0, top + 1, tick):
            svg.append(f'<line x1="{sx(t)}" y1="{head}" x2="{sx(t)}" y2="{y_axis}" stroke="#eee"/>')
            svg.append(f'<text x="{sx(t)}" y="{y_axis + 15}" text-anchor="middle">{t}</text>')
        svg.append(f'<text x="{x0 + panel_w / 2}" y="{y_axis + 32}" text-anchor="middle">'
                   f'steps to the first detection (mean, 95% CI)</text>')
        for r, (label, stats) in enumerate(rows):
            if family not in stats:
                continue
            mean, lo, hi_, _, _ = stats[family]
            y = head + r * row_h + row_h / 2
            c = colours[r % len(colours)]
            svg.append(f'<line x1="{sx(lo):.1f}" y1="{y}" x2="{sx(hi_):.1f}" y2="{y}" stroke="{c}" '
                       f'stroke-width="3"/>')
            svg.append(f'<circle cx="{sx(mean):.1f}" cy="{y}" r="4.5" fill="{c}" stroke="black" '
                       f'stroke-width="0.6"/>')
            svg.append(f'<text x="{min(sx(hi_), x0 + panel_w - 30) + 6:.1f}" y="{y - 5}" '
                       f'font-size="10">{mean:.0f}</text>')
    svg.append("</svg>")
    out.write_text("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv)
