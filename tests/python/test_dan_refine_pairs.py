"""benchmarks/dan_refine_pairs.py: it solves the instances `mrta bench dan` solves, and names its bad input.

Here rather than under tests/benchmarks/ because this is where CTest runs pytest
(with MRTA_CLI_PATH, the program under test).
"""
import csv
import importlib.util
import json

import pytest

from conftest import MRTA, SOURCE_DIR, run_benchmark_script


def run_script(*args):
    return run_benchmark_script("dan_refine_pairs.py", *args)


@pytest.mark.parametrize("args, message", [
    (["--cells", "7x3"], "--cells 7x3: not all cells of DAN's Table 1"),
    (["--cells", "fifty"], "--cells fifty: expected n x m cells"),
    (["--instances", "0"], "--instances must be 1..500"),
    (["--instances", "501"], "--instances must be 1..500"),
    (["--samples", "-1"], "--samples -1: expected 0 (greedy) or more"),
    (["--refine", "5ms,5ms"], "--refine 5ms,5ms: expected distinct budgets"),
    (["--refine", "5ms,"], "--refine 5ms,: expected distinct budgets"),
    (["--seed-offsets", "-1"], "--seed-offsets -1: expected distinct integers 0 or more"),
    (["--seed-offsets", "0,0"], "--seed-offsets 0,0: expected distinct integers"),
    (["--seed-offsets", "1,x"], "--seed-offsets 1,x: expected distinct integers"),
])
def test_bad_input_exits_2_naming_it(cli, tmp_path, args, message):
    r = run_script(*args, "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr
    assert not any(tmp_path.iterdir())  # nothing written


def test_a_missing_program_exits_2(tmp_path):
    r = run_benchmark_script("dan_refine_pairs.py", "--out", tmp_path, mrta=tmp_path / "nope", timeout=60)
    assert r.returncode == 2
    assert "no such program" in r.stderr


def test_kmeans_refine_equals_the_bench_row(cli, tmp_path):
    # The script draws DAN's instances with NumPy; `mrta bench dan` with its own
    # MT19937. With a round budget both are deterministic, so the means agree
    # only if the instances, seeds and pipeline do.
    code, _, err = cli("bench", "dan", "--quick", "--cells", "50x5", "--no-shipped", "--quiet", "--out", tmp_path / "bench")
    assert code == 0, err
    with open(tmp_path / "bench" / "dan.csv") as f:
        bench = {row["method"]: row for row in csv.DictReader(f)}
    instances = int(bench["kmeans+refine"]["repetitions"])
    r = run_script("--cells", "50x5", "--instances", instances, "--refine", "2", "--agent", "minmax-depot",
                   "--out", tmp_path / "pairs")
    assert r.returncode in (0, 1), r.stderr  # 1: the agent's mean above kmeans', a result, not an error
    record = json.loads((tmp_path / "pairs" / "dan_refine_pairs.json").read_text())
    (row,) = record["rows"]
    assert row["instances"] == instances
    assert row["kmeans_refine"] == pytest.approx(float(bench["kmeans+refine"]["mean_cost"]), abs=1e-6)
    assert row["agent_better"] + row["agent_worse"] <= instances
    assert 0 <= row["kmeans_at_bound"] <= instances
    assert (r.returncode == 0) == row["target_met"]


def test_the_sampled_start_is_the_solve_it_names(cli, tmp_path):
    # --samples S: the agent's row is `mrta solve --agent A --samples S --refine B` on each of DAN's instances. The
    # search often ends on the same plan from either start, so a wrapper also records what each solve was asked.
    spec = importlib.util.spec_from_file_location("pairs", SOURCE_DIR / "benchmarks" / "dan_refine_pairs.py")
    pairs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pairs)
    wrapper, calls = tmp_path / "mrta", tmp_path / "calls.txt"
    wrapper.write_text(f'#!/bin/sh\necho "$*" >> {calls}\nexec {MRTA.resolve()} "$@"\n')
    wrapper.chmod(0o755)
    r = run_benchmark_script("dan_refine_pairs.py", "--cells", "50x5", "--instances", 2, "--refine", "2",
                             "--agent", "minmax-depot", "--samples", 4, "--out", tmp_path / "pairs", mrta=wrapper)
    assert r.returncode in (0, 1), r.stderr
    solves = [line for line in calls.read_text().splitlines() if "--instance" in line and "probe.csv" not in line]
    assert len(solves) == 4
    assert all(("--samples 4" in line) == ("--agent minmax-depot" in line) for line in solves)
    record = json.loads((tmp_path / "pairs" / "dan_refine_pairs.json").read_text())
    assert record["agent_samples"] == 4
    costs = []
    for i in range(2):
        path = tmp_path / f"{i}.csv"
        pairs.np.savetxt(path, pairs.dan_instance(50, i).astype(pairs.np.float64), delimiter=",", fmt="%.17g")
        code, out, err = cli("solve", "--instance", path, "--seed", i, "--robots", 5, "--objective", "max", "--depot", 0,
                             "--refine", 2, "--json", "--agent", "minmax-depot", "--samples", 4)
        assert code == 0, err
        costs.append(json.loads(out)["cost"])
    assert record["rows"][0]["agent_refine"] == pytest.approx(sum(costs) / 2, rel=1e-12)
    assert "# Learned start (best of 4)" in (tmp_path / "pairs" / "dan_refine_pairs.md").read_text()


def test_several_budgets_give_a_row_each_and_a_chart(cli, tmp_path):
    # Round budgets are deterministic: each budget's row must be what a run with that budget alone gives.
    r = run_script("--cells", "50x5", "--instances", 2, "--refine", "1,3", "--agent", "minmax-depot",
                   "--out", tmp_path / "both")
    assert r.returncode in (0, 1), r.stderr
    rows = json.loads((tmp_path / "both" / "dan_refine_pairs.json").read_text())["rows"]
    assert [row["refine"] for row in rows] == ["1", "3"]
    for row in rows:
        assert row["kmeans_ms"] > 0 and row["agent_ms"] > 0
        alone = run_script("--cells", "50x5", "--instances", 2, "--refine", row["refine"], "--agent", "minmax-depot",
                           "--out", tmp_path / row["refine"])
        assert alone.returncode in (0, 1), alone.stderr
        (single,) = json.loads((tmp_path / row["refine"] / "dan_refine_pairs.json").read_text())["rows"]
        assert single["kmeans_refine"] == row["kmeans_refine"] and single["agent_refine"] == row["agent_refine"]
    chart = (tmp_path / "both" / "dan_refine_pairs.svg").read_text()
    assert chart.startswith("<svg") and chart.count("<polyline") == 1 and "n=50, m=5" in chart
    assert not (tmp_path / "1" / "dan_refine_pairs.svg").exists()  # one budget: no chart


def test_seed_offsets_solve_each_instance_once_per_seed_and_pool_them(cli, tmp_path):
    # --seed-offsets K1,K2 replicates a run with the search's randomness drawn afresh: instance i is solved with
    # `mrta solve --seed i+K` for each K. With a round budget the plans are deterministic, so the row must pool
    # exactly those solves, and each seed's mean difference must be what a run with that offset alone gives.
    spec = importlib.util.spec_from_file_location("pairs", SOURCE_DIR / "benchmarks" / "dan_refine_pairs.py")
    pairs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pairs)
    common = ["--cells", "50x5", "--instances", 2, "--refine", "2", "--agent", "minmax-depot"]
    r = run_script(*common, "--seed-offsets", "7,20", "--out", tmp_path / "both")
    assert r.returncode in (0, 1), r.stderr
    record = json.loads((tmp_path / "both" / "dan_refine_pairs.json").read_text())
    (row,) = record["rows"]
    assert record["seed_offsets"] == [7, 20] and row["seed_offsets"] == [7, 20]
    kmeans = []
    for offset in (7, 20):
        for i in range(2):
            path = tmp_path / f"{i}.csv"
            pairs.np.savetxt(path, pairs.dan_instance(50, i).astype(pairs.np.float64), delimiter=",", fmt="%.17g")
            code, out, err = cli("solve", "--instance", path, "--seed", i + offset, "--robots", 5, "--objective", "max",
                                 "--depot", 0, "--refine", 2, "--json", "--allocator", "kmeans")
            assert code == 0, err
            kmeans.append(json.loads(out)["cost"])
    assert row["kmeans_refine"] == pytest.approx(sum(kmeans) / 4, rel=1e-12)
    assert row["agent_better"] + row["agent_worse"] <= 4 and row["kmeans_at_bound"] <= 4
    for offset, pooled in zip((7, 20), row["seed_diff_pct"]):
        alone = run_script(*common, "--seed-offsets", offset, "--out", tmp_path / str(offset))
        assert alone.returncode in (0, 1), alone.stderr
        (single,) = json.loads((tmp_path / str(offset) / "dan_refine_pairs.json").read_text())["rows"]
        assert single["diff_pct"] == pytest.approx(pooled, abs=1e-12)
    assert row["diff_pct"] == pytest.approx(sum(row["seed_diff_pct"]) / 2, abs=1e-12)
    table = (tmp_path / "both" / "dan_refine_pairs.md").read_text()
    assert "seeded with its index + each of 7, 20" in table and "| 2 × 2 seeds |" in table
