#!/usr/bin/python3
"""Per-step overhead of aif.vector.CollectReturnVectorEnv from Python against the C++ loop.

Two vector envs of N sub-environments (planner-driven: step_agent(), reset(seed=seed), the same
episodes) take K steps each: one from a Python loop (obs views, reward/terminated/truncated
copies, infos, final_obs and final_info for the episodes that end), the other in one C++ loop
(aif.EpisodeBatch._run_steps: EpisodeBatch::step() K times, nothing returned). The two alternate
for a few rounds, so that load from elsewhere on a shared machine slows both alike; the
overhead is python / C++ - 1, the median of the rounds' ratios (and from the best time of
each). A third run per round times step_agent()'s C++ step and the Python around it apart
(overhead_split: outside / inside), which the machine's load disturbs far less than the ratio
of two runs. Also checks that the observation is a view of the batch's buffer.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vector_bench.py [--envs 64]
        [--threads 1] [--steps 300] [--rounds 5] [--rays current|sensed] [--json]
"""

import argparse
import json
import statistics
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


def split_seconds(a):
    """step_agent()'s two parts timed apart within one run (same load for both): the C++ step
    (EpisodeBatch.step, GIL released) and everything else (the Python around it, the returns)."""
    envs = make(a)
    step, results, clock = envs.batch.step, envs._results, time.perf_counter
    inside = 0.0
    t0 = clock()
    for _ in range(a.steps):
        envs._check_started("step_agent")
        t = clock()
        step()
        inside += clock() - t
        results()
    return inside, clock() - t0 - inside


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

    py, cpp, split = [], [], []
    for _ in range(a.rounds):
        cpp.append(cpp_seconds(a))
        py.append(python_seconds(a))
        split.append(split_seconds(a))
    steps = a.envs * a.steps
    result = {
        "envs": a.envs, "threads": a.threads, "rays": a.rays, "batch_steps": a.steps,
        "rounds": a.rounds,
        "cpp_steps_per_second": steps / min(cpp),
        "python_steps_per_second": steps / min(py),
        "cpp_us_per_batch_step": 1e6 * min(cpp) / a.steps,
        "python_us_per_batch_step": 1e6 * min(py) / a.steps,
        "overhead": statistics.median(p / c for p, c in zip(py, cpp)) - 1.0,
        "overhead_best": min(py) / min(cpp) - 1.0,
        "overheads": [p / c - 1.0 for p, c in zip(py, cpp)],
        "overhead_split": statistics.median(outside / inside for inside, outside in split),
        "python_us_per_batch_step_outside_cpp": 1e6 * statistics.median(o for _, o in split) / a.steps,
        "observation_zero_copy": zero_copy(a),
    }
    if a.json:
        print(json.dumps(result))
    else:
        print(f"vector env          {a.envs} envs x {a.steps} steps, {a.threads} threads, "
              f"rays {a.rays}, {a.rounds} alternating rounds (best times below)")
        print(f"C++ loop            {result['cpp_steps_per_second']:.0f} steps/s "
              f"({result['cpp_us_per_batch_step']:.0f} us per batch step)")
        print(f"Python step_agent() {result['python_steps_per_second']:.0f} steps/s "
              f"({result['python_us_per_batch_step']:.0f} us per batch step)")
        print(f"overhead            {100 * result['overhead']:.1f} % median of the rounds "
              f"({100 * result['overhead_best']:.1f} % best against best; rounds: "
              + " ".join(f"{100 * o:.1f}" for o in result["overheads"]) + ")")
        print(f"split in one run    {100 * result['overhead_split']:.1f} % median: "
              f"{result['python_us_per_batch_step_outside_cpp']:.1f} us per batch step outside "
              "the C++ step")
        print(f"observation         {'zero-copy' if result['observation_zero_copy'] else 'COPIED'}")


if __name__ == "__main__":
    main()
