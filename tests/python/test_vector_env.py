"""mrta.VectorEnv: shapes, dtypes, seeding, threads, autoreset and the env checker."""
import threading
import time

import numpy as np
import pytest

import mrta

M, N, K = 6, 30, 3


def random_actions(seed, m=M, n=N, k=K):
    return np.random.default_rng(seed).integers(0, k, size=(m, n))


def test_shapes_and_dtypes():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, seed=1)
    obs, info = env.reset()
    assert obs.shape == (M, N, 2) and obs.dtype == np.float32
    assert info["robots"].shape == (M, K, 6) and info["robots"].dtype == np.float32
    assert info["scales"].shape == (M,) and info["scales"].dtype == np.float64
    obs2, reward, terminated, truncated, info = env.step(random_actions(2))
    assert obs2.shape == (M, N, 2) and obs2.dtype == np.float32
    assert reward.shape == (M,) and reward.dtype == np.float64
    assert terminated.dtype == np.bool_ and terminated.all() and not truncated.any()
    assert info["cost"].shape == (M,) and info["rc"].shape == (M,) and info["degenerate"].dtype == np.bool_
    assert info["route_sizes"].shape == (M, K) and np.issubdtype(info["route_sizes"].dtype, np.integer)
    np.testing.assert_array_equal(reward, -info["cost"])
    np.testing.assert_array_equal(info["route_sizes"].sum(axis=1), np.full(M, N))
    assert "routes" not in info


def test_relative_features_and_docks_in_info():
    docks = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, depot="starts", starts=docks, features="relative")
    obs, info = env.reset(seed=3)
    assert obs.shape == (M, N, 8)
    assert env.feature_names[:2] == ["x", "y"] and len(env.robot_feature_names) == 6
    np.testing.assert_array_equal(info["robots"][:, :, 0], np.ones((M, K)))  # has_dock
    assert env.observation_space.contains(obs)


def test_observation_is_the_numpy_instances_in_the_unit_square():
    obs, _ = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K).reset(seed=7)
    points = np.random.default_rng(7).random((M, N, 2))
    low = points.min(axis=1, keepdims=True)
    extent = (points.max(axis=1, keepdims=True) - low).max(axis=2, keepdims=True)
    np.testing.assert_allclose(obs, (points - low) / extent, atol=1e-6)


def rollout(seed, threads, steps=3):
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, threads=threads)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for t in range(steps):
        obs, reward, _, _, info = env.step(random_actions(t))
        out += [obs, reward, info["rc"], info["route_sizes"]]
    return out


def test_same_seed_same_run_and_another_seed_another():
    a, b, c = rollout(5, 0), rollout(5, 0), rollout(6, 0)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert not np.array_equal(a[0], c[0])
    assert not np.array_equal(a[1], a[5])  # each autoreset draws new instances


def test_one_and_two_threads_give_identical_results():
    for x, y in zip(rollout(9, 1), rollout(9, 2)):
        np.testing.assert_array_equal(x, y)


def test_autoreset_is_same_step_and_final_obs_is_what_was_scored():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, seed=2)
    assert env.metadata["autoreset_mode"] == mrta.AutoresetMode.SAME_STEP
    obs, info = env.reset()
    nxt, _, _, _, step_info = env.step(random_actions(0))
    assert step_info["final_obs"] is obs and step_info["final_scales"] is info["scales"]
    assert not np.array_equal(nxt, obs)
    again, _ = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, seed=2).reset()
    np.testing.assert_array_equal(again, obs)


def test_probabilities_change_rc_only_and_routes_on_request():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K)
    actions = random_actions(1)
    env.reset(seed=4)
    _, r1, _, _, one_hot = env.step(actions, routes=True)
    env.reset(seed=4)
    uniform = np.full((M, N, K), 1.0 / K, dtype=np.float32)
    _, r2, _, _, soft = env.step(actions, probabilities=uniform)
    np.testing.assert_array_equal(r1, r2)
    assert not np.allclose(one_hot["rc"], soft["rc"])
    for m, routes in enumerate(one_hot["routes"]):
        assert sorted(sum(routes, [])) == list(range(N))
        for k, route in enumerate(routes):
            assert all(actions[m, i] == k for i in route)


def test_shared_depot_ignores_its_action():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, depot=0, objective="max")
    env.reset(seed=1)
    actions = random_actions(3)
    _, r1, _, _, info = env.step(actions)
    assert (info["route_sizes"].sum(axis=1) == N - 1).all()
    env.reset(seed=1)
    actions[:, 0] = 99
    _, r2, _, _, _ = env.step(actions)
    np.testing.assert_array_equal(r1, r2)


def test_env_checker_passes():
    mrta.check_env(mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, features="relative", depot=0))


def test_env_checker_catches_a_shared_buffer():
    class Sharing(mrta.VectorEnv):
        def reset(self, seed=None, options=None):
            obs, info = super().reset(seed, options)
            self._buffer = getattr(self, "_buffer", obs)
            self._buffer[...] = obs
            return self._buffer, info

    with pytest.raises(AssertionError, match="new array"):
        mrta.check_env(Sharing(num_envs=M, waypoints=N, robots=K))


def test_step_releases_the_gil():
    # Large enough that one step takes tens of milliseconds on any machine.
    env = mrta.VectorEnv(num_envs=8, waypoints=1000, robots=2, threads=1)
    env.reset(seed=0)
    actions = random_actions(0, 8, 1000, 2)
    window, started = [], threading.Event()

    def run():
        started.set()
        t0 = time.perf_counter()
        env.step(actions)
        window.extend([t0, time.perf_counter()])

    worker = threading.Thread(target=run)
    worker.start()
    started.wait()
    ticks = []
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    t0, t1 = window
    if t1 - t0 < 0.01:
        pytest.skip(f"the step took {1e3 * (t1 - t0):.1f} ms, too short to tell")
    inside = sum(t0 < t < t1 for t in ticks)
    assert inside >= 3, f"the main thread ran {inside} times during a {1e3 * (t1 - t0):.0f} ms step"


def test_autoreset_disabled_keeps_the_instances_until_reset():
    env = mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, seed=2, autoreset_mode=mrta.AutoresetMode.DISABLED)
    mrta.check_env(env)
    obs, _ = env.reset(seed=2)
    same, _, terminated, _, info = env.step(random_actions(0))
    again, _, _, _, _ = env.step(random_actions(1))
    assert same is not obs and again is not same and terminated.all() and "final_obs" not in info
    np.testing.assert_array_equal(same, obs)
    np.testing.assert_array_equal(again, obs)
    fresh, _ = env.reset()
    assert not np.array_equal(fresh, obs)
    with pytest.raises(ValueError, match="autoreset_mode"):
        mrta.VectorEnv(num_envs=M, waypoints=N, robots=K, autoreset_mode=mrta.AutoresetMode.NEXT_STEP)


def test_two_threads_on_one_env_get_an_error_not_a_crash():
    env = mrta.VectorEnv(num_envs=4, waypoints=200, robots=2, threads=1, seed=0)
    env.reset()
    actions = random_actions(0, 4, 200, 2)
    errors = []

    def hammer(count):
        for _ in range(count):
            try:
                env.step(actions)
            except mrta.Error as error:
                errors.append(str(error))

    worker = threading.Thread(target=hammer, args=(20,))
    worker.start()
    while worker.is_alive():
        hammer(1)
    worker.join()
    assert errors and all("in use by another thread" in e for e in errors)
    env.step(actions)  # the env still works
