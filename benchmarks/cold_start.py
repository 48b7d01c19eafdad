#!/usr/bin/env python3
"""What one `mrta solve` costs from a cold process, with the program's huge-page advice off and on.

docs/benchmarks.md, "Memory: the cold process".

A fleet that asks mrta for one plan at a time runs a fresh process each time,
so every page of working memory is touched for the first time, which costs
8-12 us a page on the virtual machine this was measured on.
cli/process_memory.hpp advises the program's first 64 MiB of heap as
transparent huge pages, and MRTA_HUGE_PAGES=0 turns the advice off.

For each cell N x K, and for the agent and for kmeans, this runs R times
`mrta solve --random N --seed 1 --robots K --objective max --depot 0 --json`
(the problem of the shipped min-max models) under `/usr/bin/time -v`, first
with MRTA_HUGE_PAGES=0 and then without it. From the plan's JSON it reads the
plan's own clock ("seconds": allocation, planning, refine) and its cost, from
time the process's minor page faults and maximum resident set size; wall is
the whole command on the script's clock (time's own is in 10 ms steps).
Medians over the repetitions. The advice must not change the plan: a cell
whose plans (the JSON but "seconds") differ between any two of its runs, off
or on, is an error (exit 1). Writes
OUT/cold_start.json and OUT/cold_start.md and prints the table; exits 2 on
bad input or a failed solve.

  benchmarks/cold_start.py --mrta build/mrta --cells 100x5,200x10 --repetitions 15 --out benchmarks/results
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
import time

NAME = "cold_start"


def fail(message):
    print(f"{NAME}: {message}", file=sys.stderr)
    sys.exit(2)


def parse_cells(text):
    try:
        cells = [tuple(int(v) for v in cell.split("x")) for cell in text.split(",")]
    except ValueError:
        cells = []
    if not cells or any(len(c) != 2 or c[0] < 2 or c[1] < 1 or c[1] > c[0] - 1 for c in cells) \
            or len(set(cells)) != len(cells):
        fail(f"--cells {text}: expected distinct N x K cells with 1 <= K < N, such as 100x5,200x10")
    return cells


def time_field(text, label):
    match = re.search(re.escape(label) + r": (\S+)", text)
    if not match:
        fail(f"/usr/bin/time -v printed no '{label}'")
    return match.group(1)


def solve_once(mrta, n, robots, method, advice):
    chooser = ["--allocator", "kmeans"] if method == "kmeans" else ["--agent", method]
    command = ["/usr/bin/time", "-v", mrta, "solve", "--random", str(n), "--seed", "1", "--robots", str(robots),
               "--objective", "max", "--depot", "0", *chooser, "--json"]
    env = dict(os.environ)
    env.pop("MRTA_HUGE_PAGES", None)
    if not advice:
        env["MRTA_HUGE_PAGES"] = "0"
    began = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    wall_ms = 1000.0 * (time.perf_counter() - began)
    if done.returncode != 0:
        fail(f"`{' '.join(command[2:])}` failed: {done.stderr.strip().splitlines()[-1] if done.stderr else ''}")
    plan = json.loads(done.stdout)
    seconds = plan.pop("seconds")
    return {"plan_ms": 1000.0 * seconds, "cost": plan["cost"], "plan": plan,
            "faults": int(time_field(done.stderr, "Minor (reclaiming a frame) page faults")),
            "wall_ms": wall_ms,
            "rss_mb": int(time_field(done.stderr, "Maximum resident set size (kbytes)")) / 1024.0}


def measure(mrta, n, robots, method, repetitions):
    row = {"n": n, "robots": robots, "method": method}
    plans = []
    for advice, key in ((False, "off"), (True, "on")):
        runs = [solve_once(mrta, n, robots, method, advice) for _ in range(repetitions)]
        plans += [r.pop("plan") for r in runs]
        row[key] = {field: statistics.median(r[field] for r in runs) for field in ("plan_ms", "faults", "wall_ms",
                                                                                  "rss_mb")}
        row[key]["cost"] = runs[0]["cost"]
        row[key]["runs"] = runs
    row["same_plan"] = all(plan == plans[0] for plan in plans)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--cells", default="100x5,200x10", help="comma-separated N x K")
    parser.add_argument("--agent", default="minmax-depot", help="the learned rows' --agent")
    parser.add_argument("--repetitions", type=int, default=15)
    parser.add_argument("--out", default="bench-results")
    options = parser.parse_args()
    cells = parse_cells(options.cells)
    if not 1 <= options.repetitions <= 1000:
        fail(f"--repetitions {options.repetitions}: expected 1..1000")
    if not os.access("/usr/bin/time", os.X_OK):
        fail("/usr/bin/time is missing (Debian: apt-get install time)")
    if not os.access(options.mrta, os.X_OK):
        fail(f"--mrta {options.mrta}: no such program")

    rows = [measure(options.mrta, n, k, method, options.repetitions) for n, k in cells
            for method in (options.agent, "kmeans")]
    changed = [row for row in rows if not row["same_plan"]]

    os.makedirs(options.out, exist_ok=True)
    command = f"benchmarks/cold_start.py --cells {options.cells} --agent {options.agent} " \
              f"--repetitions {options.repetitions}"
    meta = {"command": command, "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": f"{platform.machine()}, {os.cpu_count()} hardware threads"}
    with open(os.path.join(options.out, f"{NAME}.json"), "w") as f:
        json.dump({**meta, "rows": rows}, f, indent=2)
        f.write("\n")
    lines = ["# One `mrta solve` from a cold process, huge-page advice off / on", "", f"- command: `{command}`",
             f"- date: {meta['date']}", f"- machine: {meta['machine']}",
             "- job: `mrta solve --random N --seed 1 --robots K --objective max --depot 0 --json` under "
             "`/usr/bin/time -v`, off: MRTA_HUGE_PAGES=0; medians over the repetitions", "",
             "| N | K | method | plan ms off / on | page faults off / on | wall ms off / on | max RSS MB off / on "
             "| same plan |", "|---|---|---|---|---|---|---|---|"]
    for row in rows:
        off, on = row["off"], row["on"]
        lines.append(f"| {row['n']} | {row['robots']} | {row['method']} | {off['plan_ms']:.2f} / {on['plan_ms']:.2f} "
                     f"| {off['faults']:.0f} / {on['faults']:.0f} | {off['wall_ms']:.0f} / {on['wall_ms']:.0f} "
                     f"| {off['rss_mb']:.1f} / {on['rss_mb']:.1f} | {'no' if row in changed else 'yes'} |")
    with open(os.path.join(options.out, f"{NAME}.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main())
