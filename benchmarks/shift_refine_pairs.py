#!/usr/bin/env python3
"""Learned start against kmeans start under the same search, on the instance
families of `mrta bench shift` (benchmarks/suite/shift_families.hpp: the two
the shipped min-max model was trained on and six shapes it never saw),
instance by instance: does the learned start still help the search where a
fleet's user brings other shapes? (docs/benchmarks.md)

For each family and number of robots m, instance i (i = 0..instances-1) is
`mrta generate --family FAMILY --random N --seed i`, the i-th instance that
`mrta bench shift` solves (waypoint 0 the shared depot), solved from kmeans'
plan and from the agent's, both refined with the same search budget and seed,
and compared instance by instance (benchmarks/refine_pairs.py says how).
With --seed-offsets K1,K2,... each instance is solved once per offset, its
search seeded with i + K.

Writes OUT/shift_refine_pairs.json and OUT/shift_refine_pairs.md (and, with
several budgets, OUT/shift_refine_pairs.svg: a panel per m) and prints the
table; exits 1 if the agent's mean is above kmeans' in a row, 2 on bad input
or a failed solve.

  benchmarks/shift_refine_pairs.py --mrta build/mrta --agent minmax-depot --refine 5ms,50ms --out benchmarks/results
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # refine_pairs, also when imported from elsewhere
import refine_pairs  # noqa: E402
from refine_pairs import fail  # noqa: E402

FAMILIES = ["uniform", "clustered", "corner-depot", "central-depot", "strip", "ring", "aisles", "remote-depot"]


def write_instance(mrta, folder, family, n, i):
    """The file of the shift suite's instance i of `family` with n waypoints, and its waypoints."""
    path = os.path.join(folder, f"{family}-{n}-{i}.json")
    done = subprocess.run([mrta, "generate", "--family", family, "--random", str(n), "--seed", str(i), "--out", path],
                          capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"mrta generate --family {family} --random {n} --seed {i} failed (exit {done.returncode}): "
             f"{done.stderr.strip()}")
    with open(path) as f:
        return path, json.load(f)["waypoints"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    refine_pairs.add_arguments(parser)
    parser.add_argument("--families", default=",".join(FAMILIES), help="comma-separated, of " + ", ".join(FAMILIES))
    parser.add_argument("--robots", default="2,5,10", help="numbers of robots m, comma-separated")
    parser.add_argument("--waypoints", type=int, default=100, help="N, counting the depot (the shift suite's 100)")
    parser.add_argument("--instances", type=int, default=100, help="instances per family, 1..10000")
    args = parser.parse_args()
    families = args.families.split(",")
    unknown = [f for f in families if f not in FAMILIES]
    if unknown or len(set(families)) != len(families):
        fail(f"--families {args.families}: expected distinct names among {', '.join(FAMILIES)}")
    robots = refine_pairs.distinct_integers("--robots", args.robots, 1, "positive integers", "2,5,10")
    if args.waypoints < 2:
        fail(f"--waypoints {args.waypoints}: expected 2 or more (the depot and a target)")
    if not 1 <= args.instances <= 10000:
        fail("--instances must be 1..10000")
    budgets = refine_pairs.check_arguments(args)
    refine_pairs.check_program(args)
    with tempfile.TemporaryDirectory() as folder:
        probe, _ = write_instance(args.mrta, folder, "uniform", 50, 0)
        measured = []
        for family in families:
            files = [write_instance(args.mrta, folder, family, args.waypoints, i) for i in range(args.instances)]
            paths, bounds = [p for p, _ in files], [refine_pairs.depot_bound(w) for _, w in files]
            for m in robots:
                measured.append(({"family": family, "waypoints": args.waypoints, "robots": m}, paths, bounds, probe))
        panels = lambda rows: [(f"m = {m}", [(family, [r for r in rows if (r["family"], r["robots"]) == (family, m)])
                                             for family in families]) for m in robots]
        return refine_pairs.run(args, measured, budgets, "shift_refine_pairs", "the shift suite's families",
                                [("family", "family"), ("N", "waypoints"), ("m", "robots")], panels)


if __name__ == "__main__":
    sys.exit(main())
