#!/usr/bin/python3
"""Steps per second of Episode.step() called from a Python loop, next to `aif bench` (C++).

Both run the same default episodes (seeds seed .. seed+N-1, calibrated first, the calibration
not timed), single-threaded; only the stepping loop is timed. The two alternate for a few
rounds so that both see the same machine state; the median of each is reported. Also checks
that reading the occupancy view copies nothing (the array's data pointer is the C++ buffer).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--cli build/aif] [--json]
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import time

import aif


def python_steps_per_second(episodes, seed):
    config, scene = aif.Config(), aif.Scene.default()
    steps, seconds = 0, 0.0
    for e in range(episodes):
        ep = aif.Episode(config, scene, seed + e)
        ep.calibrate()
        step = ep.step
        t0 = time.perf_counter()
        while not ep.done:
            step()
        seconds += time.perf_counter() - t0
        steps += ep.steps
    return steps / seconds, steps


def cpp_steps_per_second(cli, episodes, seed):
    out = subprocess.run([cli, "bench", "--json", "--episodes", str(episodes), "--seed", str(seed)],
                         check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return j["steps_per_second"], j["steps"]


def occupancy_is_zero_copy():
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 0)
    ep.step()
    view = ep.occupancy
    return (view.__array_interface__["data"][0] == ep._address("occupancy") and
            not view.flags.owndata)


def main():
    default_cli = pathlib.Path(aif.__file__).resolve().parents[2] / "aif"
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=str(default_cli), help="the aif command line")
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    py, cpp = [], []
    for _ in range(a.rounds):
        c, c_steps = cpp_steps_per_second(a.cli, a.episodes, a.seed)
        p, p_steps = python_steps_per_second(a.episodes, a.seed)
        if c_steps != p_steps:
            sys.exit(f"different episodes: C++ {c_steps} steps, Python {p_steps}")
        cpp.append(c)
        py.append(p)
    result = {
        "python_steps_per_second": statistics.median(py),
        "cpp_steps_per_second": statistics.median(cpp),
        "ratio": statistics.median(py) / statistics.median(cpp),
        "steps": p_steps,
        "episodes": a.episodes,
        "occupancy_zero_copy": occupancy_is_zero_copy(),
    }
    if a.json:
        print(json.dumps(result))
    else:
        print(f"episodes            {a.episodes} ({p_steps} steps), median of {a.rounds} rounds")
        print(f"C++ aif bench       {result['cpp_steps_per_second']:.0f} steps/s")
        print(f"Python Episode.step {result['python_steps_per_second']:.0f} steps/s")
        print(f"ratio               {100 * result['ratio']:.1f} %")
        print(f"occupancy view      {'zero-copy' if result['occupancy_zero_copy'] else 'COPIED'}")


if __name__ == "__main__":
    main()
