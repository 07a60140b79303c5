#!/usr/bin/env python3
"""Gymnasium's own benchmarks of aif's envs, next to `aif bench` (C++) on the same machine.

- benchmark_step: gymnasium.make("aif/CollectReturn-v0") stepped with random primitives
  (Gymnasium's gymnasium.utils.performance.benchmark_step: sample, step, reset at the end),
  against `aif bench --set controller.kind=random` (the same episodes' work with the
  primitive chosen in C++: no planning, the routines acting as they trigger, one core).
- benchmark_vector_step: the native vector env (make_vec, vectorization_mode
  "vector_entry_point") at N envs on 1 and on 2 threads.

Rounds alternate the measures, so that each sees the same machine state; medians reported.

    PYTHONPATH=build/python build/venv/bin/python bench/python_gym_bench.py [--rounds 3] [--json]
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess

import gymnasium
from gymnasium.utils.performance import benchmark_step, benchmark_vector_step

import aif
import aif.gym  # noqa: F401  (registers the id)


def cpp_external_steps_per_second(cli, episodes):
    out = subprocess.run([cli, "bench", "--json", "--episodes", str(episodes),
                          "--set", "controller.kind=random"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["steps_per_second"]


def gym_steps_per_second(seconds):
    env = gymnasium.make(aif.gym.ENV_ID)
    env.action_space.seed(0)
    return benchmark_step(env, target_duration=seconds, seed=0)


def vector_steps_per_second(n, threads, seconds):
    envs = gymnasium.make_vec(aif.gym.ENV_ID, num_envs=n, vectorization_mode="vector_entry_point",
                              threads=threads)
    envs.action_space.seed(0)
    try:
        return benchmark_vector_step(envs, target_duration=seconds, seed=0)  # env steps / s
    finally:
        envs.close()


def main():
    default_cli = pathlib.Path(aif.__file__).resolve().parents[2] / "aif"
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=str(default_cli), help="the aif command line")
    ap.add_argument("--episodes", type=int, default=5, help="aif bench's episodes")
    ap.add_argument("--seconds", type=float, default=5.0, help="each Gymnasium benchmark's time")
    ap.add_argument("--envs", type=int, default=64)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    cpp, gym, one, two = [], [], [], []
    for _ in range(a.rounds):
        cpp.append(cpp_external_steps_per_second(a.cli, a.episodes))
        gym.append(gym_steps_per_second(a.seconds))
        one.append(vector_steps_per_second(a.envs, 1, a.seconds))
        two.append(vector_steps_per_second(a.envs, 2, a.seconds))
    m = statistics.median
    result = {
        "cpp_random_steps_per_second": m(cpp), "benchmark_step": m(gym),
        "benchmark_step_ratio": m(gym) / m(cpp),
        "vector_envs": a.envs, "vector_1_thread_steps_per_second": m(one),
        "vector_2_threads_steps_per_second": m(two), "vector_speedup": m(two) / m(one),
        "rounds": {"cpp": cpp, "gym": gym, "one": one, "two": two},
        "load_average": os.getloadavg(),
    }
    if a.json:
        print(json.dumps(result))
        return
    print(f"medians of {a.rounds} alternating rounds; load average now "
          f"{' '.join(f'{x:.1f}' for x in result['load_average'])}")
    print(f"aif bench, random primitives (C++)  {m(cpp):10,.0f} steps/s")
    print(f"Gymnasium benchmark_step            {m(gym):10,.0f} steps/s  "
          f"({100 * result['benchmark_step_ratio']:.0f} % of aif bench)")
    print(f"benchmark_vector_step, N={a.envs}, 1 thread  {m(one):10,.0f} env steps/s")
    print(f"benchmark_vector_step, N={a.envs}, 2 threads {m(two):10,.0f} env steps/s  "
          f"({result['vector_speedup']:.2f}x)")


if __name__ == "__main__":
    main()
