"""Shared fixtures of the Python tests: the mrta program (for CLI agreement) and the source tree."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("MRTA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MRTA = pathlib.Path(os.environ.get("MRTA_CLI_PATH", SOURCE_DIR / "build" / "mrta"))


def run_benchmark_script(name, *args, mrta=MRTA, timeout=240):
    """The completed run of benchmarks/NAME --mrta MRTA ARGS... (the scripts' own tests)."""
    return subprocess.run([sys.executable, str(SOURCE_DIR / "benchmarks" / name), "--mrta", str(mrta), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="session")
def cli():
    """run(args...) -> (exit code, stdout, stderr) of the mrta program CTest names (MRTA_CLI_PATH) or build/mrta."""
    path = pathlib.Path(os.environ.get("MRTA_CLI_PATH", SOURCE_DIR / "build" / "mrta"))
    if not path.exists():
        pytest.skip(f"the mrta program is not at {path} (set MRTA_CLI_PATH)")

    def run(*args):
        r = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True, timeout=120)
        return r.returncode, r.stdout, r.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """The parsed `mrta solve ... --json` of the arguments; a failing command fails the test."""

    def run(*args):
        code, out, err = cli("solve", *args, "--json")
        assert code == 0, err
        return json.loads(out)

    return run
