"""The stand-ins aif.vector uses when the ``gymnasium`` package is not importable, written to
Gymnasium's rules (gymnasium 1.x) like aif._gymlike: a ``VectorEnv`` base, ``AutoresetMode``,
``MultiDiscrete`` (the batched ``Discrete``) and ``batch_space`` for the spaces aif.gym uses.

- ``VectorEnv`` has Gymnasium's attributes (``metadata``, ``spec``, ``render_mode``,
  ``closed``, ``num_envs``, the single and batched spaces, a seeded ``np_random``) and methods
  (``reset`` seeds ``np_random`` from an int seed, ``close`` calls ``close_extras`` once,
  ``unwrapped``, context manager);
- ``batch_space`` makes what ``gymnasium.vector.utils.batch_space`` makes: a ``Box`` of shape
  ``(n, *shape)`` from a ``Box`` or a ``MultiBinary`` (dtype kept), a ``MultiDiscrete`` of n
  times ``Discrete.n`` (with its start), a ``Dict`` of batched spaces;
- ``MultiDiscrete.contains`` checks the dtype as Gymnasium does (integers only, of the shape,
  ``start <= x < start + nvec``); ``sample`` draws int64.
"""

import enum

import numpy as np

from . import _gymlike


class AutoresetMode(enum.Enum):
    """gymnasium.vector.AutoresetMode: when a sub-environment whose episode ended restarts."""

    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class MultiDiscrete(_gymlike.Space):
    """Independent integers: x[i] in {start[i], ..., start[i] + nvec[i] - 1} (int64)."""

    def __init__(self, nvec, dtype=np.int64, seed=None, start=None):
        self.nvec = np.array(nvec, dtype=dtype, copy=True)
        if np.any(self.nvec <= 0):
            raise ValueError(f"MultiDiscrete: nvec: expected positive integers, got {nvec!r}")
        self.start = (np.zeros(self.nvec.shape, dtype=dtype) if start is None
                      else np.array(start, dtype=dtype, copy=True))
        super().__init__(self.nvec.shape, dtype, seed)

    def sample(self, mask=None):
        if mask is not None:
            raise ValueError("MultiDiscrete.sample: masks are not supported")
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype) + self.start

    def contains(self, x):
        if isinstance(x, (list, tuple)):
            x = np.array(x)
        if not isinstance(x, np.ndarray) or not np.issubdtype(x.dtype, np.integer):
            return False
        return bool(x.shape == self.shape and np.all(self.start <= x) and
                    np.all(x - self.start < self.nvec))

    def __repr__(self):
        if np.any(self.start != 0):
            return f"MultiDiscrete({self.nvec}, start={self.start})"
        return f"MultiDiscrete({self.nvec})"

    def __eq__(self, other):
        return (isinstance(other, MultiDiscrete) and self.dtype == other.dtype and
                np.array_equal(self.nvec, other.nvec) and np.array_equal(self.start, other.start))


def batch_space(space, n=1):
    """n copies of `space` as one space, as gymnasium.vector.utils.batch_space does."""
    if isinstance(space, _gymlike.Box):
        low = np.repeat(space.low[np.newaxis], n, axis=0)
        high = np.repeat(space.high[np.newaxis], n, axis=0)
        return _gymlike.Box(low, high, low.shape, dtype=space.dtype)
    if isinstance(space, _gymlike.MultiBinary):
        return _gymlike.Box(0, 1, (n,) + space.shape, dtype=space.dtype)
    if isinstance(space, _gymlike.Discrete):
        return MultiDiscrete(np.full((n,), space.n, dtype=space.dtype), dtype=space.dtype,
                             start=np.full((n,), space.start, dtype=space.dtype))
    if isinstance(space, _gymlike.Dict):
        return _gymlike.Dict({k: batch_space(s, n) for k, s in space.spaces.items()})
    raise TypeError(f"batch_space: {type(space).__name__} is not one of the spaces aif.gym uses")


class VectorEnv(_gymlike.SeededRandom):
    """The part of ``gymnasium.vector.VectorEnv`` aif.vector relies on."""

    metadata = {}
    spec = None
    render_mode = None
    closed = False
    observation_space = None
    action_space = None
    single_observation_space = None
    single_action_space = None
    num_envs = None

    def reset(self, *, seed=None, options=None):
        self._seed_np_random(seed)

    def step(self, actions):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def close(self, **kwargs):
        if self.closed:
            return
        self.close_extras(**kwargs)
        self.closed = True

    def close_extras(self, **kwargs):
        pass

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        if not getattr(self, "closed", True):
            self.close()
