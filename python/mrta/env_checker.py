"""check_env: the checks of gymnasium.utils.env_checker.check_env, for a vector env such as mrta.VectorEnv.

Raises AssertionError naming the first check that fails:
  - the spaces and metadata a vector env declares (num_envs, single_*/batched spaces, autoreset_mode);
  - reset(seed) -> (obs, info) with obs in observation_space; the same seed gives the same obs;
  - step(sample) -> (obs, reward, terminated, truncated, info) of the declared types and shapes;
  - no hidden sharing: the arrays one call returned are unchanged by the calls after it.
"""
import numpy as np


def _check_step_types(env, result):
    assert isinstance(result, tuple) and len(result) == 5, "step must return (obs, reward, terminated, truncated, info)"
    obs, reward, terminated, truncated, info = result
    m = env.num_envs
    assert env.observation_space.contains(obs), "step's obs must lie in observation_space"
    assert isinstance(reward, np.ndarray) and reward.shape == (m,) and np.issubdtype(reward.dtype, np.floating), \
        "reward must be a float array (num_envs,)"
    for name, flags in (("terminated", terminated), ("truncated", truncated)):
        assert isinstance(flags, np.ndarray) and flags.shape == (m,) and flags.dtype == np.bool_, \
            f"{name} must be a bool array (num_envs,)"
    assert isinstance(info, dict), "info must be a dict"
    assert np.all(np.isfinite(reward)), "reward must be finite"


def check_env(env, seed=0):
    """Runs the checks on `env` (it is reset and stepped); returns None or raises AssertionError."""
    m = env.num_envs
    assert isinstance(m, int) and m >= 1, "num_envs must be a positive int"
    assert env.observation_space.shape == (m,) + env.single_observation_space.shape, \
        "observation_space must be single_observation_space batched num_envs times"
    assert env.action_space.shape == (m,) + env.single_action_space.shape, \
        "action_space must be single_action_space batched num_envs times"
    assert "autoreset_mode" in env.metadata, "metadata must declare autoreset_mode"

    result = env.reset(seed=seed)
    assert isinstance(result, tuple) and len(result) == 2, "reset must return (obs, info)"
    obs, info = result
    assert isinstance(info, dict), "reset's info must be a dict"
    assert env.observation_space.contains(obs), "reset's obs must lie in observation_space"
    again, _ = env.reset(seed=seed)
    assert np.array_equal(obs, again), "reset with one seed must give the same obs"
    assert again is not obs, "reset must return a new array"

    kept = obs.copy()
    actions = env.action_space.sample()
    assert env.action_space.contains(actions), "action_space.sample() must lie in action_space"
    first = env.step(actions)
    _check_step_types(env, first)
    kept_step = [first[0].copy(), first[1].copy()]
    second = env.step(actions)
    _check_step_types(env, second)
    assert np.array_equal(again, kept), "a later step changed an obs that reset returned"
    assert np.array_equal(first[0], kept_step[0]) and np.array_equal(first[1], kept_step[1]), \
        "a later step changed the obs or reward an earlier step returned"
    assert first[0] is not second[0], "each step must return a new obs"
    assert np.all(first[2]), "every episode is one allocation: terminated must be all True"
