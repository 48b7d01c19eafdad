"""examples/train_torch.py trains a few steps and validates."""
import os
import subprocess
import sys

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
