"""The stand-ins aif.gym uses when the ``gymnasium`` package is not importable: an ``Env`` base
and the spaces it needs (``Space``, ``Discrete``, ``Box``, ``MultiBinary``, ``Dict``), written to
Gymnasium's rules (gymnasium 1.x) so code written against Gymnasium behaves the same here:

- ``contains`` checks the dtype: a ``Box`` holds arrays whose dtype casts safely to its own
  (``np.can_cast``), of its shape, within its bounds; a ``Discrete`` holds Python or NumPy
  integers (not floats, not arrays of shape other than ``()``);
- ``Dict`` sorts its keys (a mapping with keys that cannot be compared keeps its order);
- ``Box.sample`` stays within the bounds: uniform where both are finite, an exponential from
  the finite one where one is, a standard normal where neither is; integer boxes round down;
- ``Discrete.sample`` returns a ``np.int64`` (and takes a ``mask``);
- ``Env.reset`` takes ``seed`` and ``options`` as keywords only, and a seed makes ``np_random``
  ``np.random.default_rng(seed)`` (what ``gymnasium.utils.seeding.np_random`` makes).
"""

import collections.abc

import numpy as np


def _rng(seed=None):
    if seed is not None and not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise ValueError(f"seed: expected a non-negative integer or None, got {seed!r}")
    seq = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(seq)), seq.entropy


class Space:
    """Base: shape, dtype, a seedable generator, sample(), contains() and ``x in space``."""

    def __init__(self, shape=None, dtype=None, seed=None):
        self._shape = None if shape is None else tuple(int(d) for d in shape)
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
        self._np_random, entropy = _rng(seed)
        return [int(entropy) if seed is None else int(seed)]

    def sample(self, mask=None):
        raise NotImplementedError

    def contains(self, x):
        raise NotImplementedError

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """{start, ..., start + n - 1} (int64)."""

    def __init__(self, n, seed=None, start=0):
        if not (isinstance(n, (int, np.integer)) and n > 0):
            raise ValueError(f"Discrete: n: expected a positive integer, got {n!r}")
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def sample(self, mask=None):
        if mask is None:
            return self.start + self.np_random.integers(self.n)
        mask = np.asarray(mask)
        if mask.dtype != np.int8 or mask.shape != (int(self.n),):
            raise ValueError(f"Discrete.sample: mask: expected an int8 array of shape ({self.n},), "
                             f"got {mask.dtype} {mask.shape}")
        valid = np.flatnonzero(mask == 1)
        if valid.size == 0:
            return self.start
        return self.start + np.int64(self.np_random.choice(valid))

    def contains(self, x):
        if isinstance(x, int):
            value = np.int64(x)
        elif isinstance(x, (np.generic, np.ndarray)) and (
                np.issubdtype(x.dtype, np.integer) and x.shape == ()):
            value = np.int64(x)
        else:
            return False
        return bool(self.start <= value < self.start + self.n)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class Box(Space):
    """The product of intervals [low, high] of a fixed shape (float32 unless told)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        shape = tuple(int(d) for d in shape)
        try:
            low = np.broadcast_to(np.asarray(low, np.float64), shape).copy()
            high = np.broadcast_to(np.asarray(high, np.float64), shape).copy()
        except ValueError:
            raise ValueError(f"Box: low {np.shape(low)} and high {np.shape(high)} do not fit "
                             f"shape {shape}") from None
        if np.any(np.isnan(low)) or np.any(np.isnan(high)) or np.any(low > high):
            raise ValueError("Box: expected low <= high everywhere (and no NaN)")
        self.bounded_below = -np.inf < low
        self.bounded_above = np.inf > high
        self.low = low.astype(dtype)
        self.high = high.astype(dtype)
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self, mask=None):
        if mask is not None:
            raise ValueError("Box.sample: masks are not supported")
        integer = self.dtype.kind in "iub"
        low = self.low.astype(np.float64)
        high = self.high.astype(np.float64) + (1.0 if integer else 0.0)
        out = np.empty(self.shape, dtype=np.float64)
        lo, hi = self.bounded_below, self.bounded_above
        both, neither, only_low, only_high = lo & hi, ~lo & ~hi, lo & ~hi, ~lo & hi
        r = self.np_random
        out[neither] = r.normal(size=int(neither.sum()))
        out[only_low] = low[only_low] + r.exponential(size=int(only_low.sum()))
        out[only_high] = high[only_high] - r.exponential(size=int(only_high.sum()))
        out[both] = r.uniform(low[both], high[both])
        if integer:
            out = np.floor(out)
            out = np.clip(out, np.where(lo, low, -np.inf), np.where(hi, high - 1.0, np.inf))
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape and
                    np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class MultiBinary(Space):
    """n flags in {0, 1} (int8)."""

    def __init__(self, n, seed=None):
        self.n = n
        shape = (int(n),) if isinstance(n, (int, np.integer)) else tuple(int(d) for d in n)
        super().__init__(shape, np.int8, seed)

    def sample(self, mask=None):
        if mask is not None:
            raise ValueError("MultiBinary.sample: masks are not supported")
        return self.np_random.integers(0, 2, size=self.shape, dtype=self.dtype)

    def contains(self, x):
        if isinstance(x, collections.abc.Sequence):
            x = np.array(x)
        return bool(isinstance(x, np.ndarray) and self.shape == x.shape and
                    np.all(np.logical_or(x == 0, x == 1)))

    def __repr__(self):
        return f"MultiBinary({self.n})"

    def __eq__(self, other):
        return isinstance(other, MultiBinary) and self.shape == other.shape


class Dict(Space, collections.abc.Mapping):
    """A dict of named spaces, keys sorted."""

    def __init__(self, spaces=None, seed=None, **spaces_kwargs):
        spaces = dict(spaces or {}, **spaces_kwargs)
        try:
            spaces = dict(sorted(spaces.items()))
        except TypeError:  # keys that cannot be compared keep their order
            pass
        for key, space in spaces.items():
            if not isinstance(space, Space):
                raise TypeError(f"Dict: {key!r}: expected a Space, got {type(space).__name__}")
        self.spaces = spaces
        super().__init__(None, None, None)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        if seed is None:
            return [s for space in self.spaces.values() for s in space.seed(None)]
        super().seed(seed)
        subseeds = self._np_random.integers(np.iinfo(np.int32).max, size=len(self.spaces))
        seeds = [int(seed)]
        for space, sub in zip(self.spaces.values(), subseeds):
            seeds += space.seed(int(sub))
        return seeds

    def sample(self, mask=None):
        if mask is not None:
            raise ValueError("Dict.sample: masks are not supported")
        return {k: space.sample() for k, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys() and
                all(self.spaces[k].contains(v) for k, v in x.items()))

    def __getitem__(self, key):
        return self.spaces[key]

    def __iter__(self):
        return iter(self.spaces)

    def __len__(self):
        return len(self.spaces)

    def __contains__(self, x):  # ``x in space`` is membership, as for every Space
        return self.contains(x)

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {v}" for k, v in self.spaces.items()) + ")"

    def __eq__(self, other):
        return isinstance(other, Dict) and self.spaces == other.spaces


class SeededRandom:
    """The generator gymnasium.Env and gymnasium.vector.VectorEnv both carry: ``np_random``
    (drawn from entropy on first use unless reset(seed=...) seeded it), settable (its seed then
    -1), and ``np_random_seed``. Shared by Env here and aif._gymlike_vector.VectorEnv."""

    _np_random = None
    _np_random_seed = None

    def _seed_np_random(self, seed):
        if seed is not None:
            self._np_random, self._np_random_seed = _rng(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, self._np_random_seed = _rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value
        self._np_random_seed = -1

    @property
    def np_random_seed(self):
        if self._np_random_seed is None:
            self._np_random, self._np_random_seed = _rng()
        return self._np_random_seed


class Env(SeededRandom):
    """The part of ``gymnasium.Env`` aif.gym relies on: metadata, render_mode, spec, a seeded
    ``np_random``, keyword-only ``reset(seed=, options=)``, render, close, unwrapped."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    action_space = None
    observation_space = None

    def reset(self, *, seed=None, options=None):
        self._seed_np_random(seed)

    def step(self, action):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
