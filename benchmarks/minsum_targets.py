#!/usr/bin/env python3
"""The issue-10 targets of a min-sum model, measured with `mrta solve`
(docs/benchmarks.md, models/README.md).

For each distribution (uniform; clustered: 2 + s mod 7 Gaussian blobs of
spread 0.05 for seed s, the 2..8 blobs `mrta train --distribution clustered`
draws), K in --robots and seeds 1..--instances, solves `mrta solve --random N
[--clustered C] --seed s --robots K --objective sum --min-per-robot 0` with kmeans, single-link, any
--allocator (e.g. search, the reference) and every --agent (greedy), and
reports the mean cost and the gap to kmeans.
Targets: at least 5 % below kmeans on uniform N=100, K=3..5, and not above it
on clustered. Writes OUT/minsum_targets.json and OUT/minsum_targets.md and
prints the table; exits 1 if an agent misses a target.

  benchmarks/minsum_targets.py --mrta build/mrta --agent minsum --out benchmarks/results
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys


def cost(mrta, n, robots, seed, clustered, method, allocators):
    command = [mrta, "solve", "--random", str(n), "--seed", str(seed), "--robots", str(robots), "--objective", "sum",
               "--min-per-robot", "0", "--json"]
    if clustered:
        command += ["--clustered", str(2 + seed % 7)]
    command += ["--allocator", method] if method in allocators else ["--agent", method]
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    return json.loads(done.stdout)["cost"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--agent", action="append", default=[], help="model to measure (repeatable)")
    parser.add_argument("--allocator", action="append", default=[], help="another allocator to list (repeatable)")
    parser.add_argument("--waypoints", type=int, default=100)
    parser.add_argument("--robots", type=int, nargs="+", default=[3, 4, 5])
    parser.add_argument("--instances", type=int, default=50)
    parser.add_argument("--out", default="bench-results")
    args = parser.parse_args()
    allocators = ["kmeans", "single-link", *args.allocator]
    methods = [*allocators, *args.agent]
    rows = []
    for distribution in ("uniform", "clustered"):
        for robots in args.robots:
            means = {m: statistics.mean(cost(args.mrta, args.waypoints, robots, s, distribution == "clustered", m,
                                             allocators) for s in range(1, args.instances + 1)) for m in methods}
            for m in methods:
                gap = 100.0 * (means[m] / means["kmeans"] - 1.0)
                target = None
                if m in args.agent:
                    target = gap <= -5.0 if distribution == "uniform" else gap <= 0.0
                rows.append({"distribution": distribution, "robots": robots, "method": m, "mean_cost": means[m],
                             "vs_kmeans_pct": gap, "target_met": target})
    os.makedirs(args.out, exist_ok=True)
    record = {"command": " ".join(sys.argv), "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
              "machine": platform.processor() or platform.machine(), "waypoints": args.waypoints,
              "instances": args.instances, "rows": rows}
    with open(os.path.join(args.out, "minsum_targets.json"), "w") as f:
        json.dump(record, f, indent=2)
    lines = [f"# Min-sum targets: N={args.waypoints}, seeds 1..{args.instances}, greedy", "",
             f"- command: `{record['command']}`", f"- date: {record['date']}", "",
             "Target for a model: at least 5 % below kmeans on uniform instances, not above it on clustered ones.", "",
             "| distribution | K | method | mean cost | vs kmeans | target |", "|---|---|---|---|---|---|"]
    for r in rows:
        mark = "" if r["target_met"] is None else ("met" if r["target_met"] else "**missed**")
        lines.append(f"| {r['distribution']} | {r['robots']} | {r['method']} | {r['mean_cost']:.4f} | "
                     f"{r['vs_kmeans_pct']:+.2f} % | {mark} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "minsum_targets.md"), "w") as f:
        f.write(text)
    print(text)
    return 1 if any(r["target_met"] is False for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
