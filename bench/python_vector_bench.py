#!/usr/bin/python3
"""Per-step overhead of aif.vector.CollectReturnVectorEnv from Python against the C++ loop.

Two vector envs of N sub-environments (planner-driven: step_agent(), reset(seed=seed), the same
episodes) take K steps each: one from a Python loop (obs views, reward/terminated/truncated
copies, infos, final_obs and final_info for the episodes that end), the other in one C++ loop
(aif.EpisodeBatch._run_steps: EpisodeBatch::step() K times, nothing returned). The two alternate
for a few rounds; the best time of each is kept (the machine may be shared) and the overhead is
python / C++ - 1. Also checks that the observation is a view of the batch's buffer.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vector_bench.py [--envs 64]
        [--threads 1] [--steps 300] [--rounds 5] [--rays current|sensed] [--json]
"""

import argparse
import json
import time

from aif.vector import CollectReturnVectorEnv


def make(a):
    envs = CollectReturnVectorEnv(num_envs=a.envs, threads=a.threads, rays=a.rays)
    envs.reset(seed=a.seed)
    return envs


def python_seconds(a):
    envs = make(a)
    step = envs.step_agent
    t0 = time.perf_counter()
    for _ in range(a.steps):
        step()
    return time.perf_counter() - t0


def cpp_seconds(a):
    return make(a).batch._run_steps(a.steps)


def zero_copy(a):
    envs = make(a)
    obs, *_ = envs.step_agent()
    rays = obs["rays"]
    return (rays.__array_interface__["data"][0] == envs.batch._address("rays") and
            not rays.flags.owndata)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=64)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rays", default="current", choices=["current", "sensed"])
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    py, cpp = [], []
    for _ in range(a.rounds):
        cpp.append(cpp_seconds(a))
        py.append(python_seconds(a))
    steps = a.envs * a.steps
    result = {
        "envs": a.envs, "threads": a.threads, "rays": a.rays, "batch_steps": a.steps,
        "rounds": a.rounds,
        "cpp_steps_per_second": steps / min(cpp),
        "python_steps_per_second": steps / min(py),
        "cpp_us_per_batch_step": 1e6 * min(cpp) / a.steps,
        "python_us_per_batch_step": 1e6 * min(py) / a.steps,
        "overhead": min(py) / min(cpp) - 1.0,
        "observation_zero_copy": zero_copy(a),
    }
    if a.json:
        print(json.dumps(result))
    else:
        print(f"vector env          {a.envs} envs x {a.steps} steps, {a.threads} threads, "
              f"rays {a.rays}, best of {a.rounds} rounds")
        print(f"C++ loop            {result['cpp_steps_per_second']:.0f} steps/s "
              f"({result['cpp_us_per_batch_step']:.0f} us per batch step)")
        print(f"Python step_agent() {result['python_steps_per_second']:.0f} steps/s "
              f"({result['python_us_per_batch_step']:.0f} us per batch step)")
        print(f"overhead            {100 * result['overhead']:.1f} %")
        print(f"observation         {'zero-copy' if result['observation_zero_copy'] else 'COPIED'}")


if __name__ == "__main__":
    main()
