"""benchmarks/shift_refine_pairs.py: it solves the instances `mrta bench shift` solves, and names its bad input.

Here rather than under tests/benchmarks/ because this is where CTest runs pytest
(with MRTA_CLI_PATH, the program under test).
"""
import csv
import importlib.util
import json

import pytest

from conftest import SOURCE_DIR, run_benchmark_script


def run_script(*args):
    return run_benchmark_script("shift_refine_pairs.py", *args)


@pytest.mark.parametrize("args, message", [
    (["--families", "rings"], "--families rings: expected distinct names among uniform, clustered"),
    (["--families", "ring,ring"], "--families ring,ring: expected distinct names"),
    (["--robots", "0"], "--robots 0: expected distinct positive integers"),
    (["--robots", "2,2"], "--robots 2,2: expected distinct positive integers"),
    (["--robots", "two"], "--robots two: expected distinct positive integers"),
    (["--waypoints", "1"], "--waypoints 1: expected 2 or more"),
    (["--instances", "0"], "--instances must be 1..10000"),
    (["--refine", "5ms,5ms"], "--refine 5ms,5ms: expected distinct budgets"),
    (["--seed-offsets", "x"], "--seed-offsets x: expected distinct integers"),
    (["--samples", "-2"], "--samples -2: expected 0 (greedy) or more"),
])
def test_bad_input_exits_2_naming_it(cli, tmp_path, args, message):
    r = run_script(*args, "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("shift_refine_pairs: ") and message in r.stderr
    assert not any(tmp_path.iterdir())  # nothing written


def test_kmeans_refine_equals_the_bench_rows(cli, tmp_path):
    # The script writes the shift suite's instances with `mrta generate --family`; with a round budget both
    # pipelines are deterministic, so the means agree only if the instances, seeds and pipeline do.
    code, _, err = cli("bench", "shift", "--quick", "--no-shipped", "--quiet", "--out", tmp_path / "bench")
    assert code == 0, err
    with open(tmp_path / "bench" / "shift.csv") as f:
        bench = {(row["instance"], row["robots"]): row for row in csv.DictReader(f) if row["method"] == "kmeans+refine"}
    assert set(bench) == {("uniform N=100", "5"), ("ring N=100", "5")}
    instances = int(bench[("uniform N=100", "5")]["repetitions"])
    r = run_script("--families", "uniform,ring", "--robots", 5, "--instances", instances, "--refine", "2",
                   "--out", tmp_path / "pairs")
    assert r.returncode in (0, 1), r.stderr  # 1: the agent's mean above kmeans', a result, not an error
    rows = json.loads((tmp_path / "pairs" / "shift_refine_pairs.json").read_text())["rows"]
    assert [(row["family"], row["waypoints"], row["robots"]) for row in rows] == [("uniform", 100, 5), ("ring", 100, 5)]
    for row in rows:
        assert row["kmeans_refine"] == pytest.approx(float(bench[(f"{row['family']} N=100", "5")]["mean_cost"]),
                                                     abs=1e-6)
        assert row["instances"] == instances and row["agent_better"] + row["agent_worse"] <= instances
    table = (tmp_path / "pairs" / "shift_refine_pairs.md").read_text()
    assert "| family | N | m | refine |" in table and "| ring | 100 | 5 | 2 |" in table


def test_several_budgets_draw_a_panel_per_number_of_robots(cli, tmp_path):
    r = run_script("--families", "uniform,aisles", "--robots", "2,3", "--instances", 1, "--refine", "1,2",
                   "--out", tmp_path)
    assert r.returncode in (0, 1), r.stderr
    rows = json.loads((tmp_path / "shift_refine_pairs.json").read_text())["rows"]
    assert len(rows) == 2 * 2 * 2
    chart = (tmp_path / "shift_refine_pairs.svg").read_text()
    assert chart.count("<polyline") == 4 and "m = 2" in chart and "m = 3" in chart and "aisles" in chart


def test_the_families_are_the_suites(cli):
    # The script's default list must not drift from benchmarks/suite/shift_families.hpp, which `mrta generate
    # --help` lists after "waypoint 0 its shared depot:".
    spec = importlib.util.spec_from_file_location("shift_pairs", SOURCE_DIR / "benchmarks" / "shift_refine_pairs.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    code, out, err = cli("generate", "--help")
    assert code == 0, err
    listed = " ".join(out.split()).split("waypoint 0 its shared depot: ")[1].split(" --out")[0]
    assert script.FAMILIES == listed.split(", ")
