"""benchmarks/cold_start.py: the huge-page advice off and on gives the same plans, and bad input is named.

Here rather than under tests/benchmarks/ because this is where CTest runs pytest
(with MRTA_CLI_PATH, the program under test).
"""
import json
import os

import pytest

from conftest import run_benchmark_script


def run_script(*args):
    return run_benchmark_script("cold_start.py", *args)


@pytest.mark.parametrize("args, message", [
    (["--cells", "100"], "--cells 100: expected distinct N x K cells"),
    (["--cells", "100x5,100x5"], "--cells 100x5,100x5: expected distinct N x K cells"),
    (["--cells", "5x5"], "--cells 5x5: expected distinct N x K cells with 1 <= K < N"),
    (["--cells", "ax3"], "--cells ax3: expected distinct N x K cells"),
    (["--repetitions", "0"], "--repetitions 0: expected 1..1000"),
])
def test_bad_input_exits_2_naming_it(cli, tmp_path, args, message):
    r = run_script(*args, "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("cold_start: ") and message in r.stderr
    assert not any(tmp_path.iterdir())  # nothing written


def test_a_failed_solve_exits_2_naming_it(cli, tmp_path):
    if not os.access("/usr/bin/time", os.X_OK):
        pytest.skip("/usr/bin/time is missing (Debian: apt-get install time)")
    r = run_script("--cells", "30x3", "--agent", "no-such-model", "--repetitions", 1, "--out", tmp_path)
    assert r.returncode == 2 and "failed" in r.stderr and "no-such-model" in r.stderr, r.stderr
    assert not any(tmp_path.iterdir())
    r = run_script("--cells", "30x3", "--mrta", tmp_path / "no-mrta", "--out", tmp_path)
    assert r.returncode == 2 and f"--mrta {tmp_path / 'no-mrta'}: no such program" in r.stderr, r.stderr
    assert not any(tmp_path.iterdir())


def test_the_advice_leaves_every_plan_as_it_was(cli, tmp_path):
    if not os.access("/usr/bin/time", os.X_OK):
        pytest.skip("/usr/bin/time is missing (Debian: apt-get install time)")
    r = run_script("--cells", "30x3,60x5", "--repetitions", 2, "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    rows = json.loads((tmp_path / "cold_start.json").read_text())["rows"]
    assert [(row["n"], row["robots"], row["method"]) for row in rows] == \
        [(30, 3, "minmax-depot"), (30, 3, "kmeans"), (60, 5, "minmax-depot"), (60, 5, "kmeans")]
    for row in rows:
        for mode in ("off", "on"):
            assert len(row[mode]["runs"]) == 2
            assert all(run["cost"] == row[mode]["cost"] for run in row[mode]["runs"])  # a seeded solve repeats
            assert row[mode]["faults"] > 0 and row[mode]["plan_ms"] > 0 and row[mode]["rss_mb"] > 0
        assert row["same_plan"] and row["off"]["cost"] == row["on"]["cost"]
    table = (tmp_path / "cold_start.md").read_text()
    assert "| 60 | 5 | kmeans |" in table and table.count("| yes |") == 4
