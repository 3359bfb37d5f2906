"""Observation and action spaces: gymnasium.spaces when gymnasium is
importable, else small classes with the same names, attributes and
semantics (shape, dtype, low, high, n, start, nvec, seed, sample, contains),
so that code written for gymnasium runs unchanged. Debian 12 packages no
gymnasium, which is why these exist."""
import numpy as np

from .seeding import np_random

try:
    from gymnasium.spaces import Box, Dict, Discrete, MultiDiscrete, Space  # noqa: F401
    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

if not GYMNASIUM:

    class Space:
        """A set of values with a random generator of its own."""

        def __init__(self, shape=None, dtype=None, seed=None):
            self._shape = None if shape is None else tuple(int(n) for n in shape)
            self.dtype = None if dtype is None else np.dtype(dtype)
            self._np_random = None
            if seed is not None:
                self.seed(seed)

        @property
        def shape(self):
            return self._shape

        @property
        def np_random(self):
            if self._np_random is None:
                self.seed()
            return self._np_random

        def seed(self, seed=None):
            self._np_random, seed = np_random(seed)
            return [seed]

        def contains(self, x):
            raise NotImplementedError

        def __contains__(self, x):
            return self.contains(x)

        def sample(self, mask=None):
            raise NotImplementedError

    class Box(Space):
        """Arrays of one shape and dtype between low and high (inclusive)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            dtype = np.dtype(dtype)
            if shape is None:
                shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
            shape = tuple(int(n) for n in shape)
            self.low = np.full(shape, low, dtype=np.float64).astype(dtype) if np.isscalar(low) or \
                np.ndim(low) == 0 else np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
            self.high = np.full(shape, high, dtype=np.float64).astype(dtype) if np.isscalar(high) or \
                np.ndim(high) == 0 else np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: low must not exceed high")
            super().__init__(shape, dtype, seed)

        def is_bounded(self, manner="both"):
            below = bool(np.all(np.isfinite(self.low)))
            above = bool(np.all(np.isfinite(self.high)))
            return {"both": below and above, "below": below, "above": above}[manner]

        def sample(self, mask=None):
            # As gymnasium: uniform where bounded, exponential where bounded on
            # one side, normal where unbounded; integers uniform on [low, high].
            rng = self.np_random
            if self.dtype.kind in "iu":
                return rng.integers(self.low, self.high, size=self.shape, endpoint=True).astype(self.dtype)
            low, high = self.low.astype(np.float64), self.high.astype(np.float64)
            out = np.empty(self.shape, dtype=np.float64)
            both, below, above = np.isfinite(low) & np.isfinite(high), np.isfinite(low), np.isfinite(high)
            only_low, only_high, none = below & ~above, above & ~below, ~below & ~above
            out[both] = rng.uniform(low[both], high[both])
            out[only_low] = low[only_low] + rng.exponential(size=only_low.sum())
            out[only_high] = high[only_high] - rng.exponential(size=only_high.sum())
            out[none] = rng.normal(size=none.sum())
            return np.clip(out, low, high).astype(self.dtype)

        def contains(self, x):
            if not isinstance(x, np.ndarray):
                try:
                    x = np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                        and np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return "Box(%s, %s, %s, %s)" % (self.low.min(), self.high.max(), self.shape, self.dtype)

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    class Discrete(Space):
        """The integers start, ..., start + n - 1."""

        def __init__(self, n, seed=None, start=0):
            self.n = np.int64(n)
            self.start = np.int64(start)
            if self.n <= 0:
                raise ValueError("Discrete: n must be positive")
            super().__init__((), np.int64, seed)

        def sample(self, mask=None):
            return self.start + self.np_random.integers(self.n)

        def contains(self, x):
            if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
                v = int(x)
            elif isinstance(x, np.ndarray) and x.shape == () and x.dtype.kind in "iu":
                v = int(x)
            else:
                return False
            return bool(self.start <= v < self.start + self.n)

        def __repr__(self):
            return "Discrete(%d, start=%d)" % (self.n, self.start)

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    class MultiDiscrete(Space):
        """Arrays x with start <= x < start + nvec, element by element."""

        def __init__(self, nvec, dtype=np.int64, seed=None, start=None):
            self.nvec = np.array(nvec, dtype=dtype, copy=True)
            self.start = np.zeros_like(self.nvec) if start is None else np.array(start, dtype=dtype, copy=True)
            if self.start.shape != self.nvec.shape or np.any(self.nvec <= 0):
                raise ValueError("MultiDiscrete: nvec must be positive and start of its shape")
            super().__init__(self.nvec.shape, dtype, seed)

        def sample(self, mask=None):
            return (self.start + self.np_random.integers(0, self.nvec, size=self.shape)).astype(self.dtype)

        def contains(self, x):
            if isinstance(x, (list, tuple)):
                x = np.array(x)
            if not isinstance(x, np.ndarray) or x.dtype.kind not in "iu" or x.shape != self.shape:
                return False
            return bool(np.all(self.start <= x) and np.all(x < self.start + self.nvec))

        def __repr__(self):
            return "MultiDiscrete(%s, start=%s)" % (self.nvec.tolist(), self.start.tolist())

        def __eq__(self, other):
            return (isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)
                    and np.array_equal(self.start, other.start))

    class Dict(Space):
        """Dicts with these keys, each value in its space."""

        def __init__(self, spaces=None, seed=None, **kwargs):
            spaces = dict(spaces or {}, **kwargs)
            if not all(isinstance(s, Space) for s in spaces.values()):
                raise TypeError("Dict: every value must be a Space")
            self.spaces = spaces
            super().__init__(None, None, seed)

        def seed(self, seed=None):
            # One seed for the whole, a distinct seed drawn from it for each key.
            rng, seed = np_random(seed)
            self._np_random = rng
            for space in self.spaces.values():
                space.seed(int(rng.integers(2**31)))
            return [seed]

        def sample(self, mask=None):
            return {key: space.sample() for key, space in self.spaces.items()}

        def contains(self, x):
            return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                    and all(space.contains(x[key]) for key, space in self.spaces.items()))

        def __getitem__(self, key):
            return self.spaces[key]

        def keys(self):
            return self.spaces.keys()

        def items(self):
            return self.spaces.items()

        def __iter__(self):
            return iter(self.spaces)

        def __len__(self):
            return len(self.spaces)

        def __repr__(self):
            return "Dict(%s)" % ", ".join("%r: %r" % item for item in self.spaces.items())

        def __eq__(self, other):
            return isinstance(other, Dict) and self.spaces == other.spaces
