#!/usr/bin/env python3
"""Learned start against kmeans start under the same search, on all of DAN's
test set, instance by instance (docs/benchmarks.md, issue 10's refine target).

For each cell n x m of DAN's Table 1 and each instance i of its 500 (drawn as
DAN's test.py draws them: numpy.random.seed(i), the depot np.random.rand(1, 1, 2),
then np.random.rand(1, n - 1, 2), stored as float32), solves it from kmeans'
plan and from the agent's, both refined with the same search budget and seed,
and compares them instance by instance (benchmarks/refine_pairs.py says how).
With --seed-offsets K1,K2,... each instance is solved once per offset, its
search seeded with i + K: the same instances, independent draws of the
search's randomness (one seed replicates a difference it may owe to chance).

Writes OUT/dan_refine_pairs.json and OUT/dan_refine_pairs.md (and, with several
budgets, OUT/dan_refine_pairs.svg) and prints the table; exits 1 if the agent's
mean is above kmeans' in a row, 2 on bad input or a failed solve.

  benchmarks/dan_refine_pairs.py --mrta build/mrta --agent minmax-depot --out benchmarks/results
"""
import argparse
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # refine_pairs, also when imported from elsewhere
import refine_pairs  # noqa: E402
from refine_pairs import fail  # noqa: E402

CELLS = [(50, 5), (50, 10), (100, 5), (100, 10), (200, 10), (200, 20)]


def dan_instance(n, i):
    """n x 2 float32 waypoints, the depot first, exactly as DAN's test set draws instance i."""
    np.random.seed(i)
    depot = np.random.rand(1, 1, 2)
    targets = np.random.rand(1, n - 1, 2)
    return np.concatenate([depot, targets], axis=1)[0].astype(np.float32)


def write_instance(folder, n, i, name=None):
    """The file (FOLDER/NAME, by default n-i.csv) of DAN's instance i with n waypoints, and its points."""
    points = dan_instance(n, i)
    path = os.path.join(folder, name or f"{n}-{i}.csv")
    np.savetxt(path, points.astype(np.float64), delimiter=",", fmt="%.17g")  # the float32 exactly
    return path, points


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    refine_pairs.add_arguments(parser)
    parser.add_argument("--instances", type=int, default=500, help="the first N of the 500")
    parser.add_argument("--cells", default=",".join(f"{n}x{m}" for n, m in CELLS))
    args = parser.parse_args()
    known = ", ".join(f"{n}x{m}" for n, m in CELLS)
    try:
        cells = [tuple(int(v) for v in c.split("x")) for c in args.cells.split(",")]
    except ValueError:
        fail(f"--cells {args.cells}: expected n x m cells such as 50x5,200x20")
    if any(cell not in CELLS for cell in cells):
        fail(f"--cells {args.cells}: not all cells of DAN's Table 1 ({known})")
    budgets = refine_pairs.check_arguments(args)
    if not 1 <= args.instances <= 500:
        fail("--instances must be 1..500")
    with tempfile.TemporaryDirectory() as folder:
        probe, _ = write_instance(folder, 50, 0, "probe.csv")
        measured = []
        for n, m in cells:
            files = [write_instance(folder, n, i) for i in range(args.instances)]
            measured.append(({"waypoints": n, "robots": m}, [path for path, _ in files],
                             [refine_pairs.depot_bound(points) for _, points in files], probe))
        panels = lambda rows: [("", [(f"n={n}, m={m}", [r for r in rows if (r["waypoints"], r["robots"]) == (n, m)])
                                     for n, m in cells])]
        return refine_pairs.run(args, measured, budgets, "dan_refine_pairs", "DAN's test set",
                                [("n", "waypoints"), ("m", "robots")], panels)


if __name__ == "__main__":
    sys.exit(main())
