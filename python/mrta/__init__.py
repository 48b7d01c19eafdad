"""mrta from Python: the batched C++ task-allocation environment, solvers and registries.

    import mrta
    env = mrta.VectorEnv(num_envs=32, waypoints=50, robots=3)
    obs, info = env.reset(seed=1)          # obs: float32 (M, N, F)
    obs, reward, terminated, truncated, info = env.step(actions)   # actions: int (M, N)
    plan = mrta.solve("kroA100.tsp", robots=3)   # the dict of `mrta solve --json`

docs/python.md is the reference.
"""
from mrta._mrta import (
    EnvCore,
    Error,
    Instance,
    agents,
    allocators,
    generate,
    load_instance,
    planners,
    score,
    solve,
)
from mrta.env_checker import check_env
from mrta.spaces import AutoresetMode, Box, MultiDiscrete
from mrta.vector_env import VectorEnv

__all__ = [
    "AutoresetMode",
    "Box",
    "EnvCore",
    "Error",
    "Instance",
    "MultiDiscrete",
    "VectorEnv",
    "agents",
    "allocators",
    "check_env",
    "generate",
    "load_instance",
    "planners",
    "score",
    "solve",
]
