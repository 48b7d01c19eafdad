"""Learned start against kmeans start under the same search, instance by instance:
what benchmarks/dan_refine_pairs.py (DAN's test set) and
benchmarks/shift_refine_pairs.py (the families of `mrta bench shift`) share.

A cell is a list of instance files with one number of robots m. Each instance
is solved with
`mrta solve --instance FILE --seed i+K --robots m --objective max --depot 0 --refine BUDGET --json`
once with `--allocator kmeans` and once with `--agent AGENT` (greedily, or from
the best of `--samples S` of its samples, sampled before the refine's clock
starts), for every seed offset K, and a row reports both means, the paired
difference (mean and standard error of the per-instance % difference, averaged
over the seeds first, so the error is over the instances the seeds share), how
many solves each start ends better on, and how many plans reach the lower bound
2 · max_x d(depot, x) (no tour that visits the farthest waypoint is shorter, so
such a plan is optimal). A cell the model was not trained for is run with
--force and marked. With --control, kmeans + refine runs a second time: a time
budget stops the search wherever the clock says, so the rerun's difference to
the first run is the yardstick for how much of the agent's difference is the
clock's.

Exit codes of the front ends: 0 when the agent's mean is at or below kmeans'
in every row, 1 when it is above in one, 2 on bad input or a failed solve.
"""
import datetime
import json
import math
import os
import platform
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#a6761d", "#e6ab02", "#666666"]


def fail(message):
    """Bad input or a failed solve: the message on stderr, named by the front end, and exit 2."""
    print(f"{os.path.splitext(os.path.basename(sys.argv[0]))[0]}: {message}", file=sys.stderr)
    sys.exit(2)


def add_arguments(parser):
    """The options every front end takes; each adds its own --cells and --instances."""
    parser.add_argument("--mrta", default="build/mrta")
    parser.add_argument("--agent", default="minmax-depot")
    parser.add_argument("--refine", default="50ms",
                        help="search budget of both rows; several, comma-separated (5ms,50ms), give a row each and a chart")
    parser.add_argument("--samples", type=int, default=0, help="the agent starts from its best of S samples (0: greedy)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="solves at once (one core each)")
    parser.add_argument("--seed-offsets", default="0",
                        help="seed instance i's search with i + K, once per K of this comma-separated list "
                             "(0: i, as `mrta bench` does)")
    parser.add_argument("--control", action="store_true", help="also rerun kmeans + refine (the noise yardstick)")
    parser.add_argument("--out", default="bench-results")


def check_arguments(args):
    """Fails on bad common options; returns the budgets and turns args.seed_offsets into a list."""
    budgets = budgets_of(args.refine)
    if args.samples < 0:
        fail(f"--samples {args.samples}: expected 0 (greedy) or more")
    args.seed_offsets = seed_offsets_of(args.seed_offsets)
    return budgets


def check_program(args):
    if not os.access(args.mrta, os.X_OK):
        fail(f"--mrta {args.mrta}: no such program (build it first)")


def budgets_of(text):
    """The comma-separated --refine budgets; each is checked by mrta itself on its first solve."""
    budgets = [b.strip() for b in text.split(",")]
    if not all(budgets) or len(set(budgets)) != len(budgets):
        fail(f"--refine {text}: expected distinct budgets separated by commas, such as 5ms,50ms")
    return budgets


def distinct_integers(option, text, minimum, what, example):
    """The comma-separated integers of `option`, distinct and each at least `minimum`; else fails naming them."""
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        values = []
    if not values or min(values) < minimum or len(set(values)) != len(values):
        fail(f"{option} {text}: expected distinct {what}, separated by commas, such as {example}")
    return values


def seed_offsets_of(text):
    """The comma-separated --seed-offsets: distinct integers, 0 or more."""
    return distinct_integers("--seed-offsets", text, 0, "integers 0 or more", "0,1000")


def solve(mrta, path, seed, robots, budget, method, force, samples=0):
    """(cost, seconds, 0, "") of one `mrta solve --json`, or (None, None, exit code, stderr) if it failed.
    seconds: the plan's own clock (allocation, planning and refine; not loading the model or the instance)."""
    command = [mrta, "solve", "--instance", path, "--seed", str(seed), "--robots", str(robots), "--objective", "max",
               "--depot", "0", "--refine", budget, "--json"]
    if method is None:
        command += ["--allocator", "kmeans"]
    else:
        command += ["--agent", method] + (["--force"] if force else []) + (["--samples", str(samples)] if samples else [])
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        return None, None, done.returncode, done.stderr.strip()
    plan = json.loads(done.stdout)
    return plan["cost"], plan["seconds"], 0, ""


def standard_error(values):
    """Of the mean; 0 for a single value (nothing to spread)."""
    return float(values.std(ddof=1) / math.sqrt(len(values))) if len(values) > 1 else 0.0


def depot_bound(points):
    """2 · max_x d(waypoint 0, x): no min-max plan from the depot at waypoint 0 is shorter."""
    points = np.asarray(points, dtype=np.float64)
    return 2.0 * float(np.max(np.linalg.norm(points[1:] - points[0], axis=1)))


def needs_force(mrta, agent, probe, robots):
    """Whether the model refuses K = robots on the instance file `probe` without --force (exit 2: outside its
    training record)."""
    cost, _, code, why = solve(mrta, probe, 0, robots, "1", agent, False)
    if cost is not None:
        return False
    if code != 2:
        fail(f"{agent} on K={robots} failed: {why}")
    return True


def measure_cell(args, pool, cell, paths, bounds, budget, force):
    """One row: both starts (and the control rerun) on every instance of `cell` (its identifying fields, robots
    among them) with this search budget, once per seed offset. Costs are (seeds, instances) arrays."""
    m = cell["robots"]
    methods = (None, args.agent, None) if args.control else (None, args.agent)
    jobs = [(p, i + offset, method) for offset in args.seed_offsets for i, p in enumerate(paths) for method in methods]
    results = list(pool.map(lambda j: solve(args.mrta, j[0], j[1], m, budget, j[2], force, args.samples), jobs))
    for (path, i, method), (cost, _, code, why) in zip(jobs, results):
        if cost is None:
            fail(f"{method or 'kmeans'} on {path} with --refine {budget} failed (exit {code}): {why}")
    step = len(methods)
    shape = (len(args.seed_offsets), len(paths))
    cost_of = lambda start: np.array([r[0] for r in results[start::step]]).reshape(shape)
    ms_of = lambda start: 1e3 * float(np.mean([r[1] for r in results[start::step]]))
    kmeans, agent = cost_of(0), cost_of(1)
    bound = np.array(bounds)
    diff = 100.0 * (agent - kmeans) / kmeans
    at_bound = lambda c: int(np.sum(c <= bound * (1.0 + 1e-9)))
    row = dict(cell)
    row.update({"refine": budget, "outside_training": force, "instances": len(paths),
                "seed_offsets": args.seed_offsets,
                "kmeans_refine": float(kmeans.mean()), "agent_refine": float(agent.mean()),
                "kmeans_ms": ms_of(0), "agent_ms": ms_of(1),
                "diff_pct": float(diff.mean()), "diff_se_pct": standard_error(diff.mean(axis=0)),
                "seed_diff_pct": [float(d) for d in diff.mean(axis=1)],
                "agent_better": int(np.sum(agent < kmeans)), "agent_worse": int(np.sum(agent > kmeans)),
                "kmeans_at_bound": at_bound(kmeans), "agent_at_bound": at_bound(agent),
                "target_met": bool(agent.mean() <= kmeans.mean())})
    if args.control:
        rerun = cost_of(2)
        noise = 100.0 * (rerun - kmeans) / kmeans
        row.update({"rerun_diff_pct": float(noise.mean()), "rerun_diff_se_pct": standard_error(noise.mean(axis=0)),
                    "rerun_better": int(np.sum(rerun < kmeans)), "rerun_worse": int(np.sum(rerun > kmeans))})
    return row


def write_table(args, record, rows, path, title, columns):
    """Markdown table of the rows; columns: (header, row key) of the fields that name a cell, robots last."""
    start = f"best of {args.samples}" if args.samples else "greedy"
    offsets = args.seed_offsets
    seeds = ("its index" if offsets == [0] else f"its index + {offsets[0]}" if len(offsets) == 1 else
             f"its index + each of {', '.join(map(str, offsets))} (the difference per instance averaged over the "
             f"seeds; better / worse and at bound count every solve)")
    lines = [f"# Learned start ({start}) against kmeans start, both + refine {args.refine}, {title}", "",
             f"- command: `{record['command']}`", f"- date: {record['date']}", "",
             f"Each instance solved from each start, seeded with {seeds}. Difference: mean ± standard error of "
             f"the per-instance (agent − kmeans) / kmeans. At bound: plans of length 2 · max d(depot, x), optimal. "
             f"ms: mean of the plans' own clock (allocation, planning and refine; a fresh process each, so the "
             f"agent's first pass is cold). "
             f"{'Rerun: kmeans + refine run again, its difference and better / worse against the first run. ' if args.control else ''}"
             f"Target: the agent's mean at or below kmeans'.", "",
             "| " + " | ".join(h for h, _ in columns) + " | refine | instances | kmeans+refine | agent+refine | "
             "difference | agent better / worse | at bound kmeans / agent | ms kmeans / agent |"
             + (" rerun difference | rerun better / worse |" if args.control else "") + " target |",
             "|" + "---|" * (len(columns) + 8) + ("---|---|" if args.control else "") + "---|"]
    replicas = f" × {len(offsets)} seeds" if len(offsets) > 1 else ""
    for r in rows:
        mark = "met" if r["target_met"] else "**missed**"
        outside = " [outside training]" if r["outside_training"] else ""
        cell = " | ".join(str(r[key]) for _, key in columns)
        lines.append(f"| {cell}{outside} | {r['refine']} | {r['instances']}{replicas} | "
                     f"{r['kmeans_refine']:.4f} | {r['agent_refine']:.4f} | "
                     f"{r['diff_pct']:+.3f} ± {r['diff_se_pct']:.3f} % | "
                     f"{r['agent_better']} / {r['agent_worse']} | {r['kmeans_at_bound']} / {r['agent_at_bound']} | "
                     f"{r['kmeans_ms']:.1f} / {r['agent_ms']:.1f} | "
                     + (f"{r['rerun_diff_pct']:+.3f} ± {r['rerun_diff_se_pct']:.3f} % | {r['rerun_better']} / {r['rerun_worse']} | "
                        if args.control else "") + f"{mark} |")
    text = "\n".join(lines) + "\n"
    with open(path, "w") as f:
        f.write(text)
    return text


def chart_panel(out, panel_title, series, budgets, top, low, high):
    """One panel at y = top: per series (label, rows), the difference against the budget, ± one standard error."""
    left, width, height = 80, 520, 300
    x = lambda b: left + width * (budgets.index(b) + 0.5) / len(budgets)
    y = lambda v: top + height * (high - v) / (high - low)
    out += [f'<text x="{left}" y="{top - 8}">{panel_title}</text>',
            f'<rect x="{left}" y="{top}" width="{width}" height="{height}" fill="none" stroke="#888"/>',
            f'<line x1="{left}" x2="{left + width}" y1="{y(0):.1f}" y2="{y(0):.1f}" stroke="black"/>']
    for i in range(5):
        v = low + (high - low) * i / 4
        out.append(f'<text x="{left - 6}" y="{y(v) + 4:.1f}" text-anchor="end">{v:+.2f} %</text>')
    for b in budgets:
        out.append(f'<text x="{x(b):.1f}" y="{top + height + 18}" text-anchor="middle">{b}</text>')
    out.append(f'<text x="{left + width / 2}" y="{top + height + 40}" text-anchor="middle">refine budget '
               f'(below the line the learned start ends better)</text>')
    for c, (label, rows) in enumerate(series):
        colour = COLOURS[c % len(COLOURS)]
        nudge = 4 * (c - (len(series) - 1) / 2)  # each series a little aside, so the error bars do not hide each other
        points = " ".join(f"{x(r['refine']) + nudge:.1f},{y(r['diff_pct']):.1f}" for r in rows)
        out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for r in rows:
            px = x(r["refine"]) + nudge
            out.append(f'<line x1="{px:.1f}" x2="{px:.1f}" y1="{y(r["diff_pct"] - r["diff_se_pct"]):.1f}" '
                       f'y2="{y(r["diff_pct"] + r["diff_se_pct"]):.1f}" stroke="{colour}"/>')
            out.append(f'<circle cx="{px:.1f}" cy="{y(r["diff_pct"]):.1f}" r="2.5" fill="{colour}"/>')
        out.append(f'<text x="{left + width + 12}" y="{top + 16 + 18 * c}" fill="{colour}">{label}</text>')


def write_chart(panels, budgets, path, title):
    """SVG: panels one above the other, each (title, [(label, rows)]), sharing one scale of the difference
    (agent − kmeans, %) against the search budget. Below the zero line the learned start ends better."""
    every = [r for _, series in panels for _, rows in series for r in rows]
    low = min(min(r["diff_pct"] - r["diff_se_pct"] for r in every), 0.0)
    high = max(max(r["diff_pct"] + r["diff_se_pct"] for r in every), 0.0)
    pad = 0.05 * (high - low or 1.0)
    stride = 360  # a panel's 300 and its axis labels
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="750" height="{60 + stride * len(panels)}" '
           f'font-family="sans-serif" font-size="12">',
           '<rect width="100%" height="100%" fill="white"/>',
           f'<text x="80" y="18" font-size="14">Learned start − kmeans start, both + refine, {title}</text>',
           '<text x="80" y="34">% per instance, mean ± one standard error</text>']
    for p, (panel_title, series) in enumerate(panels):
        chart_panel(out, panel_title, series, budgets, 60 + stride * p, low - pad, high + pad)
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def run(args, cells, budgets, name, title, columns, panels_of):
    """Measures every cell (fields, instance paths, bounds, probe file) at every budget with progress and an ETA
    on a terminal, writes OUT/NAME.json and OUT/NAME.md (and OUT/NAME.svg, panels_of(rows) drawn, when there
    are several budgets), prints the table and returns the exit code."""
    check_program(args)
    rows = []
    began = time.monotonic()
    with ThreadPoolExecutor(args.jobs) as pool:
        for fields, paths, bounds, probe in cells:
            force = needs_force(args.mrta, args.agent, probe, fields["robots"])
            for budget in budgets:
                rows.append(measure_cell(args, pool, fields, paths, bounds, budget, force))
                if sys.stderr.isatty():
                    done, total = len(rows), len(cells) * len(budgets)
                    elapsed = time.monotonic() - began
                    eta = elapsed / done * (total - done)
                    print(f"\r{done}/{total} cells x budgets, {elapsed:.0f} s, ETA {eta:.0f} s", end="", file=sys.stderr)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    os.makedirs(args.out, exist_ok=True)
    record = {"command": " ".join(sys.argv),
              "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
              "machine": platform.processor() or platform.machine(), "refine": args.refine, "agent": args.agent,
              "agent_samples": args.samples, "seed_offsets": args.seed_offsets, "rows": rows}
    with open(os.path.join(args.out, f"{name}.json"), "w") as f:
        json.dump(record, f, indent=2)
    print(write_table(args, record, rows, os.path.join(args.out, f"{name}.md"), title, columns))
    if len(budgets) > 1:
        write_chart(panels_of(rows), budgets, os.path.join(args.out, f"{name}.svg"), title)
    return 0 if all(r["target_met"] for r in rows) else 1
