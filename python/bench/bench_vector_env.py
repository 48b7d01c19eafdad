"""The Python overhead of mrta.VectorEnv.step over the C++ env.step it wraps (docs/python.md).

At M=32, N=100, K=3, two-opt, random labels (benchmarks/bench_env.cpp's BM_EnvStep), on
--threads planning threads, in one process, in alternating rounds so both see the same load:
    cpp step          TaskAllocationEnv::step alone, timed in C++ (BM_EnvStep's loop)
    cpp step+reset    step, then the reset that SAME_STEP autoreset does, timed in C++
    python step       VectorEnv.step: argument checks, step + reset with the GIL released,
                      the returned arrays, timed around the Python call
Prints each one's median ms per step and python / (cpp step+reset) - 1, the Python overhead.

    PYTHONPATH=build/python python3 python/bench/bench_vector_env.py --rounds 20 --repeats 20
"""
import argparse
import statistics
import time

import numpy as np

import mrta


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--threads", type=int, default=1, help="planning threads (BM_EnvStep runs 1 and 2)")
    p.add_argument("--rounds", type=int, default=20, help="alternating rounds")
    p.add_argument("--repeats", type=int, default=20, help="steps per round and method")
    args = p.parse_args()

    m, n, k = 32, 100, 3
    env = mrta.VectorEnv(num_envs=m, waypoints=n, robots=k, threads=args.threads, seed=1)
    core = mrta.EnvCore(num_envs=m, waypoints=n, robots=k, objective="sum", min_per_robot=1, depot=None,
                        starts=None, open=False, planner="two-opt", distribution="uniform", features="xy",
                        kappa=4, threads=args.threads)
    actions = np.random.default_rng(2).integers(0, k, size=(m, n))
    env.reset()
    core.reset(1)
    times = {"cpp step": [], "cpp step+reset": [], "python step": []}
    for _ in range(args.rounds):
        times["cpp step"] += core.time_steps(actions, args.repeats)
        times["cpp step+reset"] += core.time_steps(actions, args.repeats, next_seed=len(times["cpp step+reset"]) + 2)
        for _ in range(args.repeats):
            start = time.perf_counter()
            env.step(actions)
            times["python step"].append(time.perf_counter() - start)
    medians = {name: statistics.median(t) * 1e3 for name, t in times.items()}
    for name, ms in medians.items():
        print(f"{name:15s} median {ms:.3f} ms over {len(times[name])} steps")
    overhead = medians["python step"] / medians["cpp step+reset"] - 1
    print(f"python overhead over cpp step+reset: {100 * overhead:+.1f} % (threads={args.threads})")


if __name__ == "__main__":
    main()
