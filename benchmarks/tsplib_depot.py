#!/usr/bin/env python3
"""Min-max models against kmeans on every TSPLIB instance in DATA/tsplib,
from a shared depot, measured with `mrta solve` (docs/benchmarks.md).

For every <name>.tsp in DATA/tsplib (DATA: --data, else $MRTA_DATA, else
../shared/data beside the clone) and every K in --robots A:B, solves
`mrta solve --instance <name>.tsp --robots K --objective max --depot 0
--min-per-robot 0` with `--allocator kmeans` and, for every --agent, greedily,
as the best of --samples, and as the best of the same number of candidates
spread over the unit square's 8 symmetric views (`--augment 8`, --samples / 8
each, at least 1; `--force` passes on to them, for K outside a model's
range). Each cell is one real instance: where `mrta bench dan` averages
generated ones, this shows how a model fares instance by instance on maps
nobody drew for it. Writes OUT/tsplib_depot.json and OUT/tsplib_depot.md and
prints the table; exits 2 on bad input, naming it.

  benchmarks/tsplib_depot.py --mrta build/mrta --agent minmax-depot --out benchmarks/results
"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import shutil
import statistics
import subprocess
import sys


def fail(message):
    print(f"tsplib_depot.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def robot_range(text):
    low, colon, high = text.partition(":")
    try:
        low, high = int(low), int(high if colon else low)
    except ValueError:
        fail(f"--robots {text}: expected K or A:B")
    if not 1 <= low <= high:
        fail(f"--robots {text}: expected 1 <= A <= B")
    return range(low, high + 1)


def cost(mrta, instance, robots, extra):
    command = [mrta, "solve", "--instance", str(instance), "--robots", str(robots), "--objective", "max", "--depot", "0",
               "--min-per-robot", "0", "--json", *extra]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"{' '.join(command)}: {done.stderr.strip()}")
    try:
        return float(json.loads(done.stdout)["cost"])
    except (ValueError, KeyError, TypeError):
        fail(f"{' '.join(command)}: no cost in its --json output")


def gap_pct(costs, method):
    """How far METHOD's makespan is above kmeans' in one cell, in %."""
    return 100.0 * (costs[method] / costs["kmeans"] - 1.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--data", default=os.environ.get("MRTA_DATA") or
                        str(pathlib.Path(__file__).resolve().parent.parent.parent / "shared" / "data"))
    parser.add_argument("--agent", action="append", default=[], help="model to measure (repeatable)")
    parser.add_argument("--robots", default="2:10", help="K or A:B (default 2:10)")
    parser.add_argument("--samples", type=int, default=64)
    parser.add_argument("--force", action="store_true", help="let a model solve K outside its training range")
    parser.add_argument("--out", default="bench-results")
    args = parser.parse_args()
    if shutil.which(args.mrta) is None:
        fail(f"--mrta {args.mrta}: no such program (or not executable)")
    if not args.agent:
        fail("no --agent: name at least one model to measure against kmeans")
    if len(set(args.agent)) != len(args.agent):
        fail(f"--agent {' '.join(args.agent)}: a model named twice")
    robots = robot_range(args.robots)
    if args.samples < 1:
        fail(f"--samples {args.samples}: expected at least 1")
    instances = sorted(pathlib.Path(args.data, "tsplib").glob("*.tsp"))
    if not instances:
        fail(f"no TSPLIB instances (*.tsp) in {pathlib.Path(args.data, 'tsplib')}: set --data or MRTA_DATA")

    # The same number of candidates as 8 symmetric views of the square (bench dan's "8 views x 8"): the
    # model is not equivariant, and at few robots the view decides more than the sample does.
    per_view = max(1, args.samples // 8)
    methods = ["kmeans"]
    for agent in args.agent:
        methods += [f"{agent} greedy", f"{agent} best of {args.samples}", f"{agent} 8 views x {per_view}"]
    rows = []
    for instance in instances:
        for k in robots:
            costs = {"kmeans": cost(args.mrta, instance, k, ["--allocator", "kmeans"])}
            for agent in args.agent:
                model = ["--agent", agent] + (["--force"] if args.force else [])
                costs[f"{agent} greedy"] = cost(args.mrta, instance, k, model)
                costs[f"{agent} best of {args.samples}"] = cost(args.mrta, instance, k,
                                                                [*model, "--samples", str(args.samples)])
                costs[f"{agent} 8 views x {per_view}"] = cost(args.mrta, instance, k,
                                                              [*model, "--augment", "8", "--samples", str(per_view)])
            rows.append({"instance": instance.stem, "robots": k, "costs": costs})

    summary = []
    for m in methods[1:]:
        gaps = [gap_pct(r["costs"], m) for r in rows]
        summary.append({"method": m, "below_kmeans": sum(g < 0 for g in gaps), "cells": len(gaps),
                        "mean_vs_kmeans_pct": statistics.mean(gaps), "worst_vs_kmeans_pct": max(gaps)})
    os.makedirs(args.out, exist_ok=True)
    record = {"command": " ".join(sys.argv), "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
              "machine": platform.processor() or platform.machine(), "rows": rows, "summary": summary}
    with open(os.path.join(args.out, "tsplib_depot.json"), "w") as f:
        json.dump(record, f, indent=2)
    lines = [f"# Min-max from a shared depot (waypoint 0) on the {len(instances)} TSPLIB instances in the data folder", "",
             f"- command: `{record['command']}`", f"- date: {record['date']}", "",
             "Makespan in the instance's units, one solve per cell; in brackets the gap to kmeans.", "",
             "| instance | K | " + " | ".join(methods) + " |", "|---|---|" + "---|" * len(methods)]
    for r in rows:
        cells = [f"{r['costs']['kmeans']:.1f}"]
        cells += [f"{r['costs'][m]:.1f} ({gap_pct(r['costs'], m):+.1f} %)" for m in methods[1:]]
        lines.append(f"| {r['instance']} | {r['robots']} | " + " | ".join(cells) + " |")
    lines += ["", "| method | cells below kmeans | mean gap to kmeans | worst gap |", "|---|---|---|---|"]
    lines += [f"| {s['method']} | {s['below_kmeans']} of {s['cells']} | {s['mean_vs_kmeans_pct']:+.2f} % | "
              f"{s['worst_vs_kmeans_pct']:+.2f} % |" for s in summary]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "tsplib_depot.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
