"""Gymnasium's spaces and autoreset modes when gymnasium is importable, else stand-ins.

The stand-ins carry the attributes the code around a vector env reads:
Box(low, high, shape, dtype) with `shape`, `dtype`, `low`, `high`; MultiDiscrete(nvec)
with `nvec`, `shape`, `dtype`; both with `contains(x)` and `sample()`.
AutoresetMode has Gymnasium's names and values.
"""
import enum

import numpy as np

try:  # gymnasium is not installable on the Debian machines: the stand-ins below are what runs there
    from gymnasium.spaces import Box, MultiDiscrete
    from gymnasium.vector import AutoresetMode
except ImportError:

    class AutoresetMode(enum.Enum):
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"

    class Box:
        """Reals in [low, high] of one shape and dtype."""

        def __init__(self, low, high, shape, dtype=np.float32, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.low = np.full(self.shape, low, dtype=self.dtype)
            self.high = np.full(self.shape, high, dtype=self.dtype)
            self._rng = np.random.default_rng(seed)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and x.dtype == self.dtype
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        def sample(self):
            return self._rng.uniform(self.low, self.high).astype(self.dtype)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class MultiDiscrete:
        """Integers x with 0 <= x < nvec, elementwise."""

        def __init__(self, nvec, dtype=np.int64, seed=None):
            self.nvec = np.asarray(nvec, dtype=dtype)
            self.shape = self.nvec.shape
            self.dtype = np.dtype(dtype)
            self._rng = np.random.default_rng(seed)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                    and bool(np.all(x >= 0)) and bool(np.all(x < self.nvec)))

        def sample(self):
            return self._rng.integers(0, self.nvec, dtype=self.dtype)

        def __repr__(self):
            return f"MultiDiscrete({self.nvec.tolist() if self.nvec.size <= 8 else self.shape})"
