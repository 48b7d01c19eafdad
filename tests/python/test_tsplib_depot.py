"""benchmarks/tsplib_depot.py: each cell is the `mrta solve` it names, and bad input is named.

Here rather than under tests/benchmarks/ because this is where CTest runs pytest
(with MRTA_CLI_PATH, the program under test).
"""
import json
import os
import pathlib

import pytest

from conftest import SOURCE_DIR, run_benchmark_script

DATA = pathlib.Path(os.environ.get("MRTA_DATA") or SOURCE_DIR.parent / "shared" / "data")


def run_script(*args):
    return run_benchmark_script("tsplib_depot.py", *args)


@pytest.mark.parametrize("args, message", [
    (["--robots", "0"], "--robots 0: expected 1 <= A <= B"),
    (["--robots", "5:3"], "--robots 5:3: expected 1 <= A <= B"),
    (["--robots", "two"], "--robots two: expected K or A:B"),
    (["--robots", "2:"], "--robots 2:: expected K or A:B"),
    (["--samples", "0"], "--samples 0: expected at least 1"),
    (["--agent", "minmax-depot", "--agent", "minmax-depot"], "a model named twice"),
])
def test_bad_input_exits_2_naming_it(cli, tmp_path, args, message):
    r = run_script("--agent", "minmax-depot", *args, "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr
    assert not any(tmp_path.iterdir())  # nothing written


def test_no_agent_exits_2(cli, tmp_path):
    r = run_script("--out", tmp_path)
    assert r.returncode == 2
    assert "no --agent" in r.stderr
    assert not any(tmp_path.iterdir())


def test_no_instances_exits_2_naming_the_folder(cli, tmp_path):
    r = run_script("--agent", "minmax-depot", "--data", tmp_path / "empty", "--out", tmp_path / "out")
    assert r.returncode == 2
    assert f"no TSPLIB instances (*.tsp) in {tmp_path / 'empty' / 'tsplib'}" in r.stderr
    assert not (tmp_path / "out").exists()


def test_a_missing_program_exits_2(tmp_path):
    r = run_benchmark_script("tsplib_depot.py", "--out", tmp_path, mrta=tmp_path / "nope", timeout=60)
    assert r.returncode == 2
    assert "no such program" in r.stderr


def test_each_cell_is_the_solve_it_names(cli, tmp_path):
    instances = sorted((DATA / "tsplib").glob("*.tsp"))
    if not instances:
        pytest.skip(f"no TSPLIB instances in {DATA / 'tsplib'} (set MRTA_DATA)")
    r = run_script("--data", DATA, "--robots", "3", "--agent", "minmax-depot", "--samples", "4", "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    record = json.loads((tmp_path / "tsplib_depot.json").read_text())
    assert [row["instance"] for row in record["rows"]] == [p.stem for p in instances]
    first = record["rows"][0]
    for method, extra in [("kmeans", ["--allocator", "kmeans"]), ("minmax-depot greedy", ["--agent", "minmax-depot"]),
                          ("minmax-depot best of 4", ["--agent", "minmax-depot", "--samples", "4"]),
                          ("minmax-depot 8 views x 1", ["--agent", "minmax-depot", "--augment", 8, "--samples", 1])]:
        code, out, err = cli("solve", "--instance", instances[0], "--robots", 3, "--objective", "max", "--depot", 0,
                             "--min-per-robot", 0, "--json", *extra)
        assert code == 0, err
        assert first["costs"][method] == pytest.approx(json.loads(out)["cost"], rel=1e-12), method
    # Sampling keeps the greedy plan among its candidates, and the identity is among the views, so neither is worse.
    for row in record["rows"]:
        for better in ("minmax-depot best of 4", "minmax-depot 8 views x 1"):
            assert row["costs"][better] <= row["costs"]["minmax-depot greedy"] + 1e-9
    assert [s["method"] for s in record["summary"]] == ["minmax-depot greedy", "minmax-depot best of 4",
                                                        "minmax-depot 8 views x 1"]
    for summary in record["summary"]:
        assert summary["cells"] == len(instances) and 0 <= summary["below_kmeans"] <= len(instances)
    assert "| minmax-depot greedy |" in (tmp_path / "tsplib_depot.md").read_text()


def test_k_outside_the_models_range_needs_force(cli, tmp_path):
    if not sorted((DATA / "tsplib").glob("*.tsp")):
        pytest.skip(f"no TSPLIB instances in {DATA / 'tsplib'} (set MRTA_DATA)")
    r = run_script("--data", DATA, "--robots", "11", "--agent", "minmax-depot", "--samples", "2", "--out", tmp_path / "a")
    assert r.returncode == 2
    assert "trained for K 2..10" in r.stderr and "--force" in r.stderr
    assert not (tmp_path / "a").exists()
    r = run_script("--data", DATA, "--robots", "11", "--agent", "minmax-depot", "--samples", "2", "--force",
                   "--out", tmp_path / "b")
    assert r.returncode == 0, r.stderr
    assert all(row["robots"] == 11 for row in json.loads((tmp_path / "b" / "tsplib_depot.json").read_text())["rows"])
