#!/usr/bin/env python3
"""The paired difference of one metric between two `aif eval` runs of the same episodes (the same
suite or the same --scenes/--seed/--episodes): mean of B - A over the episodes both define, with
its 95% Student t interval. Pairing removes what the rooms and seeds share, which two marginal
intervals (summary.json) keep, so it tells whether a change matters on the same episodes.

    scripts/paired-difference.py RUN_A RUN_B [METRIC]    # METRIC: default steps_to_detection

One line for all the episodes, and one per room family when the runs hold more than one.
"""
import json
import math
import statistics
import sys
from pathlib import Path


def t_quantile_975(df):
    """The 97.5% quantile of Student's t (Cornish-Fisher expansion about the normal's 1.95996;
    within 0.001 of the table for df >= 10)."""
    z = 1.959963984540054
    return (z + (z**3 + z) / (4 * df) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
            + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3))


def episodes(run_dir):
    lines = (Path(run_dir) / "episodes.jsonl").read_text().splitlines()
    return {e["index"]: e for e in map(json.loads, lines)}


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    metric = argv[3] if len(argv) == 4 else "steps_to_detection"
    a, b = episodes(argv[1]), episodes(argv[2])
    shared = sorted(a.keys() & b.keys())
    families = sorted({a[i].get("family") for i in shared} - {None})
    groups = [("", shared)]
    if len(families) > 1:
        groups += [(f" ({f})", [i for i in shared if a[i].get("family") == f]) for f in families]
    for name, indices in groups:
        d = [b[i][metric] - a[i][metric] for i in indices
             if a[i][metric] is not None and b[i][metric] is not None]
        if len(d) < 2:
            sys.exit(f"{metric}{name}: fewer than two episodes define it in both runs")
        mean = statistics.fmean(d)
        half = t_quantile_975(len(d) - 1) * statistics.stdev(d) / math.sqrt(len(d))
        print(f"{metric}{name}: B - A = {mean:.1f} [{mean - half:.1f}, {mean + half:.1f}] "
              f"over {len(d)} paired episodes")


if __name__ == "__main__":
    main(sys.argv)
