"""examples/train_torch.py trains a few steps and validates; its export runs in C++ as in torch."""
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import SOURCE_DIR

pytest.importorskip("torch")


def test_the_example_trains_and_validates():
    script = SOURCE_DIR / "examples" / "train_torch.py"
    args = ["--steps", "4", "--batch", "8", "--waypoints", "20", "--validate-every", "2", "--validation-size", "8"]
    r = subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    lines = [line for line in r.stdout.splitlines() if line.startswith("step ")]
    assert [line.split(":")[0] for line in lines] == ["step 2", "step 4"]
    cost = float(lines[-1].split("validation cost ")[1].split(",")[0])
    assert 0.0 < cost <= 10.0  # the mean of R0 and the penalty 10 of a degenerate allocation


def test_an_exported_policy_runs_in_cpp_as_in_torch(tmp_path):
    sys.path.insert(0, str(SOURCE_DIR / "examples"))
    import torch
    import train_torch

    import mrta

    torch.manual_seed(3)
    policy = train_torch.MlpPolicy(2, 3, 16, 2)
    path = tmp_path / "mlp.agent"
    train_torch.export_mlp(policy, path, 3)
    obs = np.random.default_rng(0).random((4, 30, 2)).astype(np.float32)
    with torch.no_grad():
        expected = policy(torch.from_numpy(obs)).double().numpy()
    np.testing.assert_allclose(mrta.agent_logits(path, obs), expected, rtol=1e-5, atol=1e-5)
    plan = mrta.solve(random=30, seed=1, agent=path)  # mrta solve --agent runs the export
    assert plan["allocator"] == str(path) and sum(plan["route_sizes"]) == 30


def test_save_agent_refuses_a_missing_transpose_and_unknown_parameters(tmp_path):
    import mrta

    shapes = mrta.agent_parameters("mlp", robots=3, options={"hidden": "8"})
    assert shapes == {"mlp.layer0.weight": (2, 8), "mlp.layer0.bias": (1, 8),
                      "mlp.layer1.weight": (8, 3), "mlp.layer1.bias": (1, 3)}
    parameters = {name: np.zeros(shape) for name, shape in shapes.items()}
    parameters["mlp.layer0.weight"] = np.zeros((8, 2))
    with pytest.raises(ValueError, match=r"parameters\['mlp.layer0.weight'\] must have shape \(2, 8\), got \(8, 2\)"):
        mrta.save_agent(tmp_path / "a.agent", "mlp", parameters, options={"hidden": "8"})
    parameters["mlp.layer0.weight"] = np.zeros((2, 8))
    parameters["mlp.layer9.bias"] = np.zeros(3)
    with pytest.raises(ValueError, match="mlp.layer9.bias"):
        mrta.save_agent(tmp_path / "a.agent", "mlp", parameters, options={"hidden": "8"})
