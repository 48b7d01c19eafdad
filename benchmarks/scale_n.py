#!/usr/bin/env python3
"""Wall time and peak memory of `mrta solve` at large N (docs/benchmarks.md).

Runs `mrta solve --random N --robots K --allocator kmeans --planner two-opt
--json` under `/usr/bin/time -v` for each N given, R times each, and reads the
process's wall time and maximum resident set size from time, and the time
mrta reports for the solve itself (the plan's "seconds": distances,
allocation, planning; not generating the instance) and the plan's cost from
its JSON. Writes OUT/scale_n.json and OUT/scale_n.md (medians over the
repetitions) and prints the table. Exits 1 if a target is missed.

  benchmarks/scale_n.py --mrta build/mrta --sizes 20000 100000 --out benchmarks/results
"""
import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys

# Issue 11 §4: N=100,000 with K=10 under 30 s and 1 GB; N=20,000 under 3 s.
TARGETS = {20000: {"seconds": 3.0}, 100000: {"seconds": 30.0, "rss_mb": 1024.0}}


def wall_seconds(text):
    # "Elapsed (wall clock) time (h:mm:ss or m:ss): 0:02.06"
    value = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", text).group(1)
    seconds = 0.0
    for part in value.split(":"):
        seconds = 60.0 * seconds + float(part)
    return seconds


def run(mrta, n, robots, seed, extra):
    command = ["/usr/bin/time", "-v", mrta, "solve", "--random", str(n), "--robots", str(robots), "--seed", str(seed),
               "--allocator", "kmeans", "--planner", "two-opt", "--json", *extra]
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    plan = json.loads(done.stdout)
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr).group(1))
    return {"wall_s": wall_seconds(done.stderr), "rss_mb": rss_kb / 1024.0, "reported_s": plan["seconds"],
            "cost": plan["cost"], "largest_route": max(plan["route_sizes"])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--sizes", type=int, nargs="+", default=[20000, 100000])
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--out", default="bench-results")
    parser.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="more mrta solve flags")
    options = parser.parse_args()

    rows = []
    for n in options.sizes:
        runs = [run(options.mrta, n, options.robots, options.seed, options.extra) for _ in range(options.repetitions)]
        row = {"n": n, "robots": options.robots, "runs": runs}
        for key in ("wall_s", "rss_mb", "reported_s"):
            row[key] = statistics.median(r[key] for r in runs)
        row["cost"] = runs[0]["cost"]  # deterministic: every run gives the same plan
        row["largest_route"] = runs[0]["largest_route"]
        target = TARGETS.get(n, {})
        row["target"] = target
        row["met"] = all(row["wall_s" if key == "seconds" else key] < limit for key, limit in target.items())
        rows.append(row)

    os.makedirs(options.out, exist_ok=True)
    command = "benchmarks/scale_n.py --sizes " + " ".join(map(str, options.sizes)) + \
        f" --robots {options.robots} --repetitions {options.repetitions}" + \
        (" --extra " + " ".join(options.extra) if options.extra else "")
    meta = {"command": command, "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": f"{platform.machine()}, {os.cpu_count()} hardware threads"}
    with open(os.path.join(options.out, "scale_n.json"), "w") as f:
        json.dump({**meta, "rows": rows}, f, indent=2)
        f.write("\n")
    lines = ["# mrta solve at large N", "", f"- command: `{command}`", f"- date: {meta['date']}",
             f"- machine: {meta['machine']}", "- job: `mrta solve --random N --robots K --allocator kmeans "
             "--planner two-opt --json` under `/usr/bin/time -v`; medians over the repetitions", "",
             "| N | K | wall s | max RSS MB | reported s | cost | largest route | target | met |",
             "|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        target = ", ".join(f"< {v:g} s" if k == "seconds" else f"< {v:g} MB" for k, v in row["target"].items()) or "-"
        lines.append(f"| {row['n']} | {row['robots']} | {row['wall_s']:.2f} | {row['rss_mb']:.1f} | "
                     f"{row['reported_s']:.2f} | {row['cost']:.2f} | {row['largest_route']} | {target} | "
                     f"{'yes' if row['met'] else 'no'} |")
    with open(os.path.join(options.out, "scale_n.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0 if all(row["met"] for row in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
