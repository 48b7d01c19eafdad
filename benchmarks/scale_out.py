#!/usr/bin/env python3
"""Training steps/s of `mrta train` on 1..R MPI ranks (docs/scale-out.md).

Runs the same training job plainly and under `mpirun -np R` for each R given,
each with --threads 1 per rank, and reads what mrta measured itself: the
per-step wall time of every step (metrics.csv, steps_per_second; its median
over the steps after the warm-up) and, under mpirun, rank 0's exchange.json
(bytes exchanged and seconds spent in collectives per step). Writes
OUT/scale_out.json and OUT/scale_out.md and prints the table.

  benchmarks/scale_out.py --mrta build/mrta --ranks 1 2 --out benchmarks/results
  benchmarks/scale_out.py --preset fleet ...   # the shipped any-K agent's training step
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

PRESETS = {
    # The target: moe, N=50, K=3, batch 64.
    "moe": ["--agent", "moe", "--waypoints", "50", "--robots", "3", "--batch", "64"],
    # How minmax-depot's first run trained (models/README.md), at its mean N and K.
    "fleet": ["--agent", "fleet", "--waypoints", "60", "--robots", "6", "--objective", "max", "--depot", "first",
              "--min-per-robot", "0", "--lambda", "0", "--baseline", "instance", "--samples-per-instance", "8",
              "--batch", "32", "--lr", "0.0001"],
}


def run(mrta, ranks, args, steps, folder):
    command = [mrta, "train", *args, "--steps", str(steps), "--threads", "1", "--validate-every", str(steps),
               "--validation-size", "8", "--checkpoint-every", str(steps), "--quiet", "--out", folder]
    # -np 1 too: under mpirun a job of one rank runs the plain path (no MPI is initialised).
    command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), *command]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "metrics.csv")) as f:
        rates = [float(row["steps_per_second"]) for row in csv.DictReader(f)]
    exchange = {}
    if ranks > 1:
        with open(os.path.join(folder, "exchange.json")) as f:
            exchange = json.load(f)
    return rates, exchange


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--preset", choices=sorted(PRESETS), default="moe")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--steps", type=int, default=60)
    parser.add_argument("--warmup", type=int, default=10, help="first steps left out of the median")
    parser.add_argument("--out", default="bench-results")
    parser.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="more mrta train flags, e.g. --gradient-chunk 4")
    options = parser.parse_args()

    results = []
    scratch = tempfile.mkdtemp(prefix="mrta-scale-out-")
    try:
        for ranks in options.ranks:
            total = len(options.ranks)
            print(f"scale-out {options.preset}: {ranks} rank(s) ({options.ranks.index(ranks) + 1}/{total})",
                  file=sys.stderr)
            folder = os.path.join(scratch, str(ranks))
            rates, exchange = run(options.mrta, ranks, PRESETS[options.preset] + options.extra, options.steps, folder)
            seconds = [1.0 / r for r in rates[options.warmup:]]
            results.append({"ranks": ranks, "median_step_seconds": statistics.median(seconds),
                            "steps_per_second": 1.0 / statistics.median(seconds), "exchange": exchange})
    finally:
        shutil.rmtree(scratch)

    base = results[0]["steps_per_second"]
    lines = [f"# mrta train on MPI ranks: {options.preset}",
             "",
             f"- command: `benchmarks/scale_out.py --preset {options.preset} --ranks {' '.join(map(str, options.ranks))} "
             f"--steps {options.steps}{' --extra ' + ' '.join(options.extra) if options.extra else ''}`",
             f"- job: `mrta train {' '.join(PRESETS[options.preset] + options.extra)} --threads 1` per rank; median over steps "
             f"{options.warmup + 1}..{options.steps}",
             "",
             "| ranks | steps/s | vs first | bytes received per step | in collectives per step |",
             "|---|---|---|---|---|"]
    for r in results:
        e = r["exchange"]
        received = f"{e['bytes_received_per_step'] / 1e6:.2f} MB" if e else "-"
        waiting = f"{1e3 * e['exchange_seconds_per_step']:.1f} ms" if e else "-"
        lines.append(f"| {r['ranks']} | {r['steps_per_second']:.2f} | {r['steps_per_second'] / base:.2f}x | "
                     f"{received} | {waiting} |")
    table = "\n".join(lines) + "\n"
    os.makedirs(options.out, exist_ok=True)
    stem = os.path.join(options.out, f"scale_out_{options.preset}")
    with open(stem + ".json", "w") as f:
        json.dump({"preset": options.preset, "job": PRESETS[options.preset], "results": results}, f, indent=2)
    with open(stem + ".md", "w") as f:
        f.write(table)
    print(table)


if __name__ == "__main__":
    main()
