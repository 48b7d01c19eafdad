"""mrta.solve equals `mrta solve --json`; score, generate, load_instance and the registries."""
import numpy as np
import pytest
from conftest import SOURCE_DIR

import mrta


def same_plan(python_plan, cli_plan):
    """Every key and value of the CLI's JSON, the wall time aside."""
    assert set(python_plan) == set(cli_plan)
    for key in cli_plan:
        if key != "seconds":
            assert python_plan[key] == cli_plan[key], key


@pytest.mark.parametrize("python_args, cli_args", [
    (dict(random=40, seed=3, robots=3), ["--random", 40, "--seed", 3, "--robots", 3]),
    (dict(random=30, clustered=3, seed=1, robots=4, objective="max", depot=0, refine=20, allocator="spectral"),
     ["--random", 30, "--clustered", 3, "--seed", 1, "--robots", 4, "--objective", "max", "--depot", 0,
      "--refine", 20, "--allocator", "spectral"]),
    (dict(random=12, seed=2, robots=2, allocator="exact-mtsp", open=True, planner="nearest"),
     ["--random", 12, "--seed", 2, "--robots", 2, "--allocator", "exact-mtsp", "--open", "--planner", "nearest"]),
    (dict(random=100, seed=5, agent="moe-n100-k3", samples=4),
     ["--random", 100, "--seed", 5, "--agent", "moe-n100-k3", "--samples", 4]),
])
def test_solve_equals_the_cli(cli_json, python_args, cli_args):
    same_plan(mrta.solve(**python_args), cli_json(*cli_args))


def test_solve_of_a_scenario_on_grid_distances_equals_the_cli(cli_json):
    scenario = str(SOURCE_DIR / "docs" / "scenarios" / "warehouse.json")
    plan = mrta.solve(scenario=scenario, from_starts=True, distance="grid", allocator="search", search_budget="20")
    same_plan(plan, cli_json("--scenario", scenario, "--from-starts", "--distance", "grid", "--allocator", "search",
                             "--search-budget", 20))
    assert plan["scenario"] == scenario and plan["grid_resolution"] == 0.1


def test_solve_of_an_array_equals_the_cli_on_its_file(cli_json, tmp_path):
    xy = np.random.default_rng(0).random((25, 2)) * 100.0
    docks = np.array([[0.0, 0.0], [100.0, 100.0]])
    path = tmp_path / "inst.json"
    mrta.Instance(xy, docks, name="mine").save(path)
    plan = mrta.solve(mrta.Instance(xy, docks, name="mine"), robots=2, refine="5")
    same_plan(plan, cli_json("--instance", path, "--robots", 2, "--refine", 5))
    assert plan["depot"] == "starts" and plan["coordinates"] == xy.tolist()
    same_plan(mrta.solve(path, robots=2, refine=5), plan)
    starts_plan = mrta.solve(xy, starts=docks, robots=2, refine=5)
    assert starts_plan["cost"] == plan["cost"] and starts_plan["instance"] == "array"


def test_score_of_the_solved_labels_is_the_solved_cost():
    xy = np.random.default_rng(1).random((40, 2)) * 10.0
    for kwargs in (dict(), dict(depot=3, objective="max")):
        plan = mrta.solve(xy, robots=3, seed=4, **kwargs)
        labels = np.full(40, 0)
        for k, route in enumerate(plan["routes"]):
            labels[route] = k
        scored = mrta.score(xy, labels, robots=3, seed=4, routes=True, **kwargs)
        assert scored["cost"] == plan["cost"]
        assert scored["route_lengths"].tolist() == plan["route_lengths"]
        assert scored["routes"] == plan["routes"]
        batch = mrta.score(xy, np.stack([labels, (labels + 1) % 3]), robots=3, seed=4, **kwargs)
        assert batch["cost"].shape == (2,) and batch["cost"][0] == plan["cost"]


def test_generate_is_numpy_exact_and_instances_load(tmp_path):
    inst = mrta.generate(50, seed=11)
    np.testing.assert_array_equal(inst.waypoints, np.random.default_rng(11).random((50, 2)))
    assert len(inst) == 50 and inst.starts.shape == (0, 2) and inst.edge_weight == "EUC_2D"
    assert mrta.generate(50, seed=11, clusters=3).name.startswith("clustered")
    inst.save(tmp_path / "u50.json")
    loaded = mrta.load_instance(tmp_path / "u50.json")
    np.testing.assert_array_equal(loaded.waypoints, inst.waypoints)
    assert loaded.name == inst.name


def test_generate_family_is_the_shift_suites_instance(cli, tmp_path):
    # The same instance as `mrta generate --family`, bit for bit; bad names and mixed options are mrta.Error.
    inst = mrta.generate(40, seed=5, family="aisles")
    code, _, err = cli("generate", "--random", 40, "--seed", 5, "--family", "aisles", "--out", tmp_path / "a.json")
    assert code == 0, err
    np.testing.assert_array_equal(inst.waypoints, mrta.load_instance(tmp_path / "a.json").waypoints)
    assert inst.name == "aisles-n40-s5"
    with pytest.raises(ValueError, match="unknown instance family 'aisle'"):
        mrta.generate(40, family="aisle")
    with pytest.raises(ValueError, match="give one of them, not both"):
        mrta.generate(40, family="ring", clusters=3)


def test_registries_list_what_the_cli_lists(cli):
    for command, listing in (("planners", mrta.planners()), ("allocators", mrta.allocators())):
        _, out, _ = cli(command)
        assert sorted(listing) == sorted(line.split()[0] for line in out.splitlines())
    agents = mrta.agents()
    assert "mlp" in agents and agents["mlp"]["options"]["hidden"]["default"] == "128"
    _, out, _ = cli("agents")
    assert sorted(agents) == sorted(line.split(":")[0].split()[0] for line in out.splitlines() if not line.startswith(" "))
