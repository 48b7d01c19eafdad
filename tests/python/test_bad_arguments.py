"""Every bad argument raises ValueError (mrta.Error is one) naming it; none crashes."""
import numpy as np
import pytest

import mrta

M, N, K = 4, 20, 3


@pytest.fixture
def env():
    e = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K)
    e.reset(seed=0)
    return e


@pytest.mark.parametrize("actions, message", [
    (np.zeros((M, N), dtype=np.float64), "actions must have an integer dtype"),
    (np.zeros((M, N + 1), dtype=np.int64), r"actions must have shape \(M, N\) = \(4, 20\), got \(4, 21\)"),
    (np.zeros(M * N, dtype=np.int32), r"got \(80,\)"),
    (np.full((M, N), K, dtype=np.int64), r"actions\[0, 0\] = 3 is not a robot index in \[0, 3\)"),
    (np.full((M, N), -1, dtype=np.int8), r"actions\[0, 0\] = -1"),
    ("abc", "actions must"),
    (None, "actions must"),
])
def test_bad_actions(env, actions, message):
    with pytest.raises(ValueError, match=message):
        env.step(actions)


@pytest.mark.parametrize("probabilities, message", [
    (np.ones((M, N, K + 1)), r"probabilities must have shape \(M, N, K\)"),
    (np.ones((M, N, K), dtype=np.int64), "probabilities must have a float dtype"),
    (np.full((M, N, K), np.nan), "probabilities contains NaN"),
])
def test_bad_probabilities(env, probabilities, message):
    with pytest.raises(ValueError, match=message):
        env.step(np.zeros((M, N), dtype=np.int64), probabilities=probabilities)


def test_a_failed_step_changes_nothing(env):
    with pytest.raises(ValueError):
        env.step(np.full((M, N), K))
    other = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K)
    other.reset(seed=0)
    a = env.step(np.zeros((M, N), dtype=np.int64))
    b = other.step(np.zeros((M, N), dtype=np.int64))
    np.testing.assert_array_equal(a[0], b[0])


@pytest.mark.parametrize("kwargs, message", [
    (dict(num_envs=0), "num_envs must be an integer >= 1"),
    (dict(waypoints=2.5), "waypoints must be an integer"),
    (dict(robots=True), "robots must be an integer"),
    (dict(threads=-1), "threads must be an integer >= 0"),
    (dict(objective="min"), "objective"),
    (dict(planner="nope"), "nope"),
    (dict(distribution="gaussian"), "gaussian"),
    (dict(features="polar"), "polar"),
    (dict(depot="first"), "depot must be None, a waypoint index or 'starts'"),
    (dict(depot=N), "depot"),
    (dict(depot="starts"), "depot='starts' needs starts"),
    (dict(depot="starts", starts=np.zeros((K, 3))), r"starts must have shape \(rows, 2\)"),
    (dict(depot="starts", starts=np.zeros((K + 1, 2))), "start"),
    (dict(depot="starts", starts="everywhere"), "starts must be a .K, 2. array of docks or 'random'"),
    (dict(starts=np.zeros((K, 2))), "depot='starts'"),
    (dict(waypoints=2), "robots"),
])
def test_bad_env_arguments(kwargs, message):
    args = dict(num_envs=M, waypoints=N, robots=K)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        mrta.VectorEnv(**args)


def test_step_before_reset_and_bad_reset_options():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K)
    with pytest.raises(mrta.Error, match="before reset"):
        env.step(np.zeros((M, N), dtype=np.int64))
    with pytest.raises(ValueError, match="options"):
        env.reset(seed=1, options={"robots": 4})


def test_cpp_errors_keep_their_message(cli):
    with pytest.raises(mrta.Error) as raised:
        mrta.solve(random=10, planner="nope")
    code, _, err = cli("solve", "--random", 10, "--planner", "nope")
    assert code == 2
    assert err.strip() == "mrta: error: " + str(raised.value)


@pytest.mark.parametrize("call, message", [
    (lambda: mrta.solve(), "give --instance FILE or --random N"),
    (lambda: mrta.solve("no/such/file.tsp"), "no/such/file.tsp"),
    (lambda: mrta.solve(np.zeros((5, 3))), r"instance must have shape \(rows, 2\)"),
    (lambda: mrta.solve([[0.0, np.inf]]), "instance contains NaN or infinity"),
    (lambda: mrta.solve(random=10, robots=0), "robots must be >= 1"),
    (lambda: mrta.solve(random=10, augment=2), "augment must be 1 or 8"),
    (lambda: mrta.solve(random=10, allocator="nope"), "nope"),
    (lambda: mrta.solve(random=10, robots=20), "robots"),
    (lambda: mrta.solve(random=10, agent="no-such-model"), "no-such-model"),
    (lambda: mrta.solve(random=10, refine="soon"), "soon"),
    (lambda: mrta.score(np.random.rand(10, 2), np.zeros(9, dtype=int), robots=2), r"labels must have shape \(S, N\)"),
    (lambda: mrta.score(np.random.rand(10, 2), np.full(10, 2), robots=2), r"labels\[0, 0\] = 2"),
    (lambda: mrta.score(np.random.rand(10, 2), np.zeros(10), robots=2), "labels must have an integer dtype"),
    (lambda: mrta.generate(0), "n must be >= 1"),
    (lambda: mrta.Instance(np.zeros((0, 2))), "waypoints must have shape"),
    (lambda: mrta.load_instance("no/such/file.json"), "no/such/file.json"),
])
def test_bad_function_arguments(call, message):
    with pytest.raises(ValueError, match=message):
        call()
