"""Observation and action spaces in Gymnasium's convention.

With gymnasium importable, `box()` and `dict_space()` return `gymnasium.spaces.Box` and
`gymnasium.spaces.Dict`; otherwise the small classes below, which follow the same API for what
an environment loop needs: `shape`, `dtype`, `low`, `high`, `seed()`, `sample()`,
`contains()` (and `x in space`). Sampling is from `numpy.random.default_rng(seed)`, so the same
seed gives the same samples.
"""

from __future__ import annotations

import numpy as np

try:  # pragma: no cover - exercised only where gymnasium is installed
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # Debian 12 has no gymnasium package
    _gym = None
    _gym_spaces = None

HAVE_GYMNASIUM = _gym is not None


def _check_seed(seed):
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an int or None, got {type(seed).__name__} {seed!r}")
    if seed < 0 or seed >= 2**64:
        raise ValueError(f"seed = {seed} is outside the allowed range [0, 2**64)")
    return int(seed)


class Box:
    """A box in R^n: every entry between `low` and `high` (which may be ±inf)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must be <= high everywhere")
        self._rng = None
        self.seed(seed)

    def seed(self, seed=None):
        """Reseeds the sampler; returns [seed] like Gymnasium."""
        seed = _check_seed(seed)
        self._rng = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._rng

    def sample(self):
        """Uniform inside finite bounds; normal where both are infinite; exponential on a
        half-open side (Gymnasium's rule)."""
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        out = np.empty(self.shape)
        lo_f, hi_f = np.isfinite(low), np.isfinite(high)
        both = lo_f & hi_f
        out[both] = self._rng.uniform(low[both], high[both])
        free = ~lo_f & ~hi_f
        out[free] = self._rng.normal(size=int(free.sum()))
        lower = lo_f & ~hi_f
        out[lower] = low[lower] + self._rng.exponential(size=int(lower.sum()))
        upper = ~lo_f & hi_f
        out[upper] = high[upper] - self._rng.exponential(size=int(upper.sum()))
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (TypeError, ValueError):
                return False
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class Dict:
    """A dict of named Boxes (Gymnasium's spaces.Dict for what neurohex needs)."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        self.seed(seed)

    def seed(self, seed=None):
        seed = _check_seed(seed)
        seeds = np.random.SeedSequence(seed).generate_state(len(self.spaces), dtype=np.uint64)
        for (name, space), s in zip(self.spaces.items(), seeds):
            space.seed(int(s) if seed is not None else None)
        return [seed]

    def sample(self):
        return {name: space.sample() for name, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and set(x) == set(self.spaces)
                and all(self.spaces[k].contains(v) for k, v in x.items()))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v!r}" for k, v in self.spaces.items()) + ")"


def box(low, high, shape=None, dtype=np.float64):
    """gymnasium.spaces.Box when importable, else neurohex.spaces.Box."""
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym_spaces.Box(low=np.asarray(low, dtype), high=np.asarray(high, dtype),
                               shape=shape, dtype=dtype)
    return Box(low, high, shape=shape, dtype=dtype)


def dict_space(spaces):
    """gymnasium.spaces.Dict when importable, else neurohex.spaces.Dict."""
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym_spaces.Dict(spaces)
    return Dict(spaces)
