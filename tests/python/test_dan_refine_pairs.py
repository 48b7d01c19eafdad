"""benchmarks/dan_refine_pairs.py: it solves the instances `mrta bench dan` solves, and names its bad input.

Here rather than under tests/benchmarks/ because this is where CTest runs pytest
(with MRTA_CLI_PATH, the program under test).
"""
import csv
import json

import pytest

from conftest import run_benchmark_script


def run_script(*args):
    return run_benchmark_script("dan_refine_pairs.py", *args)


@pytest.mark.parametrize("args, message", [
    (["--cells", "7x3"], "--cells 7x3: not all cells of DAN's Table 1"),
    (["--cells", "fifty"], "--cells fifty: expected n x m cells"),
    (["--instances", "0"], "--instances must be 1..500"),
    (["--instances", "501"], "--instances must be 1..500"),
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
