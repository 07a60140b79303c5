#!/usr/bin/python3
"""A sixth voice written in Python: a "wall-hugging" penalty.

The voice looks at where each candidate rollout (sec 8) would take the robot and penalises
poses close to cells the occupancy map believes occupied; it enters the objective
J = sum_m w_m J_m like the paper's five voices. The script runs the default room over 20
seeds with and without it and prints the change in path length (and success, steps, blocked
steps).

    PYTHONPATH=build/python /usr/bin/python3 examples/wall_hugging.py [--weight 1.0] [--seeds 20]
"""

import argparse
import statistics

import numpy as np

import aif


class WallHugging:
    """J_wall = mean over the rollout's poses of how close each is to a believed obstacle:
    1 inside an occupied cell, falling linearly to 0 at `clearance` metres from it."""

    def __init__(self, clearance=0.45, occupied=0.65):
        self.clearance = clearance
        self.occupied = occupied
        self.penalty = None

    def prepare(self, belief, context):
        # Once per planning step: a proximity map from the occupancy view (no copy of it).
        occ = belief.occupancy >= self.occupied
        cell = belief.cell_size[0]
        radius = max(1, int(round(self.clearance / cell)))
        penalty = occ.astype(float)
        grown = occ.copy()
        for r in range(1, radius + 1):
            grown = dilate(grown)
            penalty = np.maximum(penalty, grown * (1.0 - r / (radius + 1)))
        self.penalty = penalty
        self.cell = belief.cell_size
        self.shape = penalty.shape

    def __call__(self, rollout, belief):
        poses = rollout.poses
        i = np.clip((poses[:, 0] / self.cell[0]).astype(int), 0, self.shape[1] - 1)
        j = np.clip((poses[:, 1] / self.cell[1]).astype(int), 0, self.shape[0] - 1)
        return float(self.penalty[j, i].mean())


def dilate(mask):
    """Grows a boolean map by one cell in the 8 directions."""
    g = mask.copy()
    g[1:, :] |= mask[:-1, :]
    g[:-1, :] |= mask[1:, :]
    g[:, 1:] |= mask[:, :-1]
    g[:, :-1] |= mask[:, 1:]
    g[1:, 1:] |= mask[:-1, :-1]
    g[1:, :-1] |= mask[:-1, 1:]
    g[:-1, 1:] |= mask[1:, :-1]
    g[:-1, :-1] |= mask[1:, 1:]
    return g


def run(seed, weight):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed)
    if weight > 0:
        ep.planner.add_voice("wall_hugging", weight, WallHugging())
    ep.run()
    return ep.summary()


def main():
    ap = argparse.ArgumentParser(description="path length with and without a wall-hugging voice")
    ap.add_argument("--weight", type=float, default=1.0, help="w of the wall-hugging voice")
    ap.add_argument("--seeds", type=int, default=20)
    a = ap.parse_args()

    print(f"{'seed':>4}  {'path (m)':>17}  {'steps':>11}  {'blocked':>9}  success")
    print(f"{'':>4}  {'base':>8} {'+wall':>8}  {'base':>5} {'+wall':>5}  {'base':>4} {'+wall':>4}")
    rows = []
    for seed in range(a.seeds):
        b, w = run(seed, 0.0), run(seed, a.weight)
        rows.append((b, w))
        print(f"{seed:>4}  {b['path_length_m']:8.2f} {w['path_length_m']:8.2f}  "
              f"{b['steps']:5d} {w['steps']:5d}  {b['blocked_steps']:4d} {w['blocked_steps']:4d}  "
              f"{'y' if b['success'] else 'n'}/{'y' if w['success'] else 'n'}")

    def mean(key, k):
        return statistics.mean(r[k][key] for r in rows)

    base_len, wall_len = mean("path_length_m", 0), mean("path_length_m", 1)
    print()
    print(f"mean path length   {base_len:.2f} m -> {wall_len:.2f} m "
          f"({100 * (wall_len - base_len) / base_len:+.1f} %)")
    print(f"mean steps         {mean('steps', 0):.0f} -> {mean('steps', 1):.0f}")
    print(f"mean blocked steps {mean('blocked_steps', 0):.1f} -> {mean('blocked_steps', 1):.1f}")
    print(f"successes          {sum(r[0]['success'] for r in rows)}/{len(rows)} -> "
          f"{sum(r[1]['success'] for r in rows)}/{len(rows)}")


if __name__ == "__main__":
    main()
