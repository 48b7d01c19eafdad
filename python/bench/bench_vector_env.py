"""The Python overhead of mrta.VectorEnv.step over the C++ env.step it wraps (docs/python.md).

At M=32, N=100, K=3, two-opt, random labels (benchmarks/bench_env.cpp's BM_EnvStep), on
--threads planning threads, in one process, in alternating rounds so both see the same load:
    cpp step          TaskAllocationEnv::step alone, timed in C++ (BM_EnvStep's loop)
    cpp step+reset    step, then the reset that SAME_STEP autoreset does (the same seeds, so
                      the same instances and tours as python step's), timed in C++
    python step       VectorEnv.step: argument checks, step + reset with the GIL released,
                      the returned arrays, timed around the Python call
    python step, no reset   VectorEnv.step with autoreset_mode DISABLED: the same without the reset
Prints each one's median ms per step and the Python overheads: python step / (cpp step+reset) - 1
and (python step, no reset) / (cpp step) - 1.

    PYTHONPATH=build/python python3 python/bench/bench_vector_env.py --rounds 20 --repeats 20
"""
import argparse
import statistics
import time

import numpy as np

import mrta
from mrta import vector_env as vector_env_module


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--threads", type=int, default=1, help="planning threads (BM_EnvStep runs 1 and 2)")
    p.add_argument("--rounds", type=int, default=20, help="alternating rounds")
    p.add_argument("--repeats", type=int, default=20, help="steps per round and method")
    args = p.parse_args()

    m, n, k = 32, 100, 3
    env = mrta.VectorEnv(num_envs=m, waypoints=n, robots=k, threads=args.threads, seed=1)
    kept = mrta.VectorEnv(num_envs=m, waypoints=n, robots=k, threads=args.threads, seed=1,
                          autoreset_mode=mrta.AutoresetMode.DISABLED)
    core = mrta.EnvCore(num_envs=m, waypoints=n, robots=k, objective="sum", min_per_robot=1, depot=None,
                        starts=None, open=False, planner="two-opt", distribution="uniform", features="xy",
                        kappa=4, threads=args.threads)
    actions = np.random.default_rng(2).integers(0, k, size=(m, n))
    kept.reset()
    times = {"cpp step": [], "cpp step+reset": [], "python step": [], "python step, no reset": []}
    for r in range(args.rounds):
        core.reset(1)  # the instances `kept` steps on
        times["cpp step"] += core.time_steps(actions, args.repeats)
        seed = 100 + r  # this round's instances: env.reset(seed), then its autoresets
        env.reset(seed=seed)
        core.reset(seed)
        autoreset_seeds = [vector_env_module._derive(seed, e) for e in range(1, args.repeats + 1)]
        times["cpp step+reset"] += core.time_steps(actions, args.repeats, seeds=autoreset_seeds)
        for name, vector_env in (("python step", env), ("python step, no reset", kept)):
            for _ in range(args.repeats):
                start = time.perf_counter()
                vector_env.step(actions)
                times[name].append(time.perf_counter() - start)
    medians = {name: statistics.median(t) * 1e3 for name, t in times.items()}
    for name, ms in medians.items():
        print(f"{name:22s} median {ms:.3f} ms over {len(times[name])} steps")
    for python, cpp in (("python step", "cpp step+reset"), ("python step, no reset", "cpp step")):
        print(f"{python} over {cpp}: {100 * (medians[python] / medians[cpp] - 1):+.1f} % (threads={args.threads})")


if __name__ == "__main__":
    main()
