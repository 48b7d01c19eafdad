"""mrta.VectorEnv: M one-shot task-allocation episodes per step, shaped like Gymnasium's VectorEnv.

An episode is one allocation: reset gives M instances, step(actions) plans and scores
one allocation of each, and every episode terminates there. Autoreset (metadata["autoreset_mode"]):
    SAME_STEP (default)  the obs that step returns are M new instances, drawn in the same
                         call; info["final_obs"] is the observation that was just scored
    DISABLED             step keeps the instances (its obs: a copy of them); the next step
                         scores another allocation of the same ones, reset() draws new ones

Shapes (M = num_envs, N = waypoints, K = robots, F waypoint features, G = 6):
    obs                  float32 (M, N, F)   waypoint features, unit square (env/features.hpp)
    actions              int     (M, N)      robot index in [0, K) per waypoint
    reward               float64 (M,)        -R0, unit-square units (x info["scales"]: instance units)
    terminated           bool    (M,)        always True;  truncated: always False
    info["robots"]       float32 (M, K, G)   robot features of obs (docks; zeros without)
    info["scales"]       float64 (M,)        instance units per unit-square unit of obs
    info["cost"]         float64 (M,)        R0 of the scored allocation (= -reward)
    info["rc"]           float64 (M,)        MinCut Rc of the probabilities given (else the one-hot actions)
    info["degenerate"]   bool    (M,)        some robot got fewer than min_per_robot waypoints
    info["route_sizes"]  int64   (M, K)      waypoints per robot
    info["routes"]       list (M) of K lists of waypoint indices, with step(..., routes=True)
    info["final_obs"], info["final_robots"], info["final_scales"]: the scored episode's obs, robots, scales
                                             (SAME_STEP only)
Every array returned is new: the env never writes into an array it returned.

Seeds: reset(seed=s) draws the instances of numpy.random.default_rng(s).random((M, N, 2));
the e-th autoreset after it draws from seed derive(s, e), fixed by s alone, so a run
repeats exactly, on any number of threads.
"""
import numpy as np

from mrta import _mrta
from mrta.spaces import AutoresetMode, Box, MultiDiscrete

_MASK = (1 << 64) - 1

# Bounds of each waypoint feature (env/features.hpp), unit-square units.
_FEATURE_BOUNDS = {
    "x": (0.0, 1.0), "y": (0.0, 1.0), "dx": (-1.0, 1.0), "dy": (-1.0, 1.0),
    "dist": (0.0, np.sqrt(2.0)), "cos": (-1.0, 1.0), "sin": (-1.0, 1.0), "depot": (0.0, 1.0),
}


def _derive(seed, index):
    """The seed of autoreset `index` after reset(seed): a splitmix64 step, fixed by (seed, index)."""
    z = (seed + 0x9E3779B97F4A7C15 * (index + 1)) & _MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    return z ^ (z >> 31)


def _positive_int(name, value, minimum=1):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


class VectorEnv:
    """M task-allocation episodes per step (see the module's docstring for shapes and units).

    depot: None (free depots: each tour a closed cycle), a waypoint index (a shared depot,
    not allocated; its action is ignored), or "starts" (robot k leaves from its dock:
    starts=(K, 2) unit-square docks, or starts="random" for new docks per instance).
    distribution: "uniform", "clustered", "mixed", "apart" or "varied"; features: "xy" (F=2) or "relative" (F=8).
    threads: planning threads (0: all cores); results do not depend on it.
    autoreset_mode: AutoresetMode.SAME_STEP or AutoresetMode.DISABLED (see the module's docstring).
    """

    render_mode = None

    def __init__(self, num_envs=32, waypoints=50, robots=3, objective="sum", depot=None, starts=None,
                 planner="two-opt", distribution="uniform", features="xy", min_per_robot=1, open=False,
                 kappa=4, threads=0, seed=None, autoreset_mode=AutoresetMode.SAME_STEP):
        if autoreset_mode not in (AutoresetMode.SAME_STEP, AutoresetMode.DISABLED):
            raise ValueError(f"autoreset_mode must be AutoresetMode.SAME_STEP or DISABLED, got {autoreset_mode!r}")
        self.metadata = {"autoreset_mode": autoreset_mode, "render_modes": []}
        self._core = _mrta.EnvCore(
            num_envs=_positive_int("num_envs", num_envs), waypoints=_positive_int("waypoints", waypoints),
            robots=_positive_int("robots", robots), objective=objective,
            min_per_robot=_positive_int("min_per_robot", min_per_robot, 0), depot=depot, starts=starts,
            open=bool(open), planner=planner, distribution=distribution, features=features,
            kappa=_positive_int("kappa", kappa), threads=_positive_int("threads", threads, 0))
        self.num_envs = self._core.num_envs
        self.feature_names = list(self._core.feature_names)
        self.robot_feature_names = list(self._core.robot_feature_names)
        low = np.array([_FEATURE_BOUNDS[f][0] for f in self.feature_names], dtype=np.float32)
        high = np.array([_FEATURE_BOUNDS[f][1] for f in self.feature_names], dtype=np.float32)
        n, k = self._core.waypoints, self._core.robots

        def box(shape):  # bounds as full arrays, as gymnasium's Box wants them with a shape
            return Box(np.broadcast_to(low, shape).copy(), np.broadcast_to(high, shape).copy(), shape, np.float32)

        self.single_observation_space = box((n, len(low)))
        self.observation_space = box((self.num_envs, n, len(low)))
        self.single_action_space = MultiDiscrete(np.full(n, k))
        self.action_space = MultiDiscrete(np.full((self.num_envs, n), k))
        self._seed = None if seed is None else int(seed) & _MASK
        self._resets = 0
        self._obs = None

    def reset(self, seed=None, options=None):
        """New instances: from `seed`, else the next of the current seed's stream. -> (obs, info)."""
        if options:
            raise ValueError(f"options are not supported, got {options!r}")
        if seed is not None:
            self._seed, self._resets = int(seed) & _MASK, 0
        elif self._seed is None:
            self._seed, self._resets = int(np.random.SeedSequence().generate_state(1, np.uint64)[0]), 0
        obs, robots, scales = self._core.reset(self._upcoming_seed())
        self._resets += 1
        self._obs, self._robots, self._scales = obs, robots, scales
        return obs, {"robots": robots, "scales": scales}

    def step(self, actions, probabilities=None, routes=False):
        """Plan and score `actions` (int (M, N)); probabilities (M, N, K) feed Rc. Then SAME_STEP autoresets."""
        if self._obs is None:
            raise _mrta.Error("environment: step() called before reset()")
        m = self.num_envs
        if self.metadata["autoreset_mode"] == AutoresetMode.DISABLED:
            out = self._core.step(actions, probabilities, routes, None)
            info = {key: out[key] for key in ("cost", "rc", "degenerate", "route_sizes")}
            info["robots"], info["scales"] = self._robots.copy(), self._scales.copy()
            obs = self._obs.copy()
        else:
            out = self._core.step(actions, probabilities, routes, self._upcoming_seed())
            self._resets += 1
            info = {key: out[key] for key in ("cost", "rc", "degenerate", "route_sizes", "robots", "scales")}
            info["final_obs"], info["final_robots"], info["final_scales"] = self._obs, self._robots, self._scales
            self._obs, self._robots, self._scales = out["obs"], out["robots"], out["scales"]
            obs = self._obs
        if routes:
            info["routes"] = out["routes"]
        return obs, -out["cost"], np.ones(m, dtype=bool), np.zeros(m, dtype=bool), info

    def close(self):
        """Nothing to release: the C++ workers stop when the env is collected."""

    def _upcoming_seed(self):
        return self._seed if self._resets == 0 else _derive(self._seed, self._resets)

    def __repr__(self):
        return (f"mrta.VectorEnv(num_envs={self.num_envs}, waypoints={self._core.waypoints}, "
                f"robots={self._core.robots})")
