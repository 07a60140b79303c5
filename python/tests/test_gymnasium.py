"""aif.gym with gymnasium importable: CollectReturnEnv is a gymnasium.Env with gymnasium.spaces,
registered as aif/CollectReturn-v0.

Debian 12 has no gymnasium package, so test_with_a_gymnasium_stand_in runs aif.gym against a
STAND-IN: a minimal fake `gymnasium` module put into sys.modules for that test only (its spaces
reuse aif._gymlike's, which test_gym_spaces.py checks against Gymnasium's rules). It shows that
aif.gym takes Env, the spaces and register() from whatever `gymnasium` is importable. The tests
below it use the real package and are skipped where it is not installed."""

import importlib
import sys
import types

import numpy as np
import pytest

import aif
import aif.gym
from aif import _gymlike
from aif.vector import CollectReturnVectorEnv  # imported before any stand-in is in sys.modules


def make_stand_in():
    """A fake gymnasium: Env, spaces, registry, register() and make() (no wrappers)."""
    gym = types.ModuleType("gymnasium")
    gym.__stand_in__ = True
    spaces = types.ModuleType("gymnasium.spaces")

    class Space(_gymlike.Space):
        pass

    for name in ("Discrete", "Box", "MultiBinary", "Dict"):
        setattr(spaces, name, type(name, (getattr(_gymlike, name), Space), {}))
    spaces.Space = Space

    class Env:
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = np.random.default_rng(seed)

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

    gym.Env, gym.spaces, gym.registry = Env, spaces, {}

    def load(entry_point):
        module, attr = entry_point.split(":")
        return getattr(importlib.import_module(module), attr)

    def register(id, entry_point=None, vector_entry_point=None, kwargs=None):
        gym.registry[id] = types.SimpleNamespace(entry_point=entry_point, kwargs=dict(kwargs or {}),
                                                 vector_entry_point=vector_entry_point)

    def make(id, **kwargs):
        spec = gym.registry[id]
        return load(spec.entry_point)(**{**spec.kwargs, **kwargs})

    def make_vec(id, num_envs=1, vectorization_mode=None, **kwargs):
        # gymnasium 1.x's make_vec, its vector-entry-point branch only (the default when the
        # spec has one).
        spec = gym.registry[id]
        if vectorization_mode not in (None, "vector_entry_point"):
            raise NotImplementedError(f"the stand-in has no {vectorization_mode!r} mode")
        if spec.vector_entry_point is None:
            raise RuntimeError(f"{id} has no vector entry point")
        return load(spec.vector_entry_point)(num_envs=num_envs, **{**spec.kwargs, **kwargs})

    gym.register, gym.make, gym.make_vec = register, make, make_vec
    return gym


@pytest.fixture
def gym_stand_in(monkeypatch):
    """aif.gym imported afresh with the stand-in as `gymnasium`; everything restored after."""
    stand_in = make_stand_in()
    original = sys.modules["aif.gym"]
    monkeypatch.setitem(sys.modules, "gymnasium", stand_in)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", stand_in.spaces)
    monkeypatch.delitem(sys.modules, "aif.gym")
    monkeypatch.setattr(aif, "gym", original)  # the original comes back at teardown
    fresh = importlib.import_module("aif.gym")
    assert fresh is not original and fresh.HAVE_GYMNASIUM
    return stand_in, fresh


def test_with_a_gymnasium_stand_in(gym_stand_in):
    gym, module = gym_stand_in
    assert module.ENV_ID in gym.registry
    assert gym.registry[module.ENV_ID].entry_point == "aif.gym:CollectReturnEnv"
    env = gym.make(module.ENV_ID, max_steps=60)
    assert isinstance(env, gym.Env) and isinstance(env, module.CollectReturnEnv)
    assert isinstance(env.action_space, gym.spaces.Discrete)
    assert isinstance(env.observation_space, gym.spaces.Dict)
    assert all(isinstance(s, gym.spaces.Space) for s in env.observation_space.spaces.values())
    assert isinstance(env.observation_space["has_object"], gym.spaces.MultiBinary)
    c = gym.make(module.ENV_ID, action_type="continuous")
    assert isinstance(c.action_space, gym.spaces.Box)
    obs, info = env.reset(seed=4)
    assert obs in env.observation_space
    env.action_space.seed(4)
    for _ in range(60):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs in env.observation_space
        if terminated or truncated:
            break
    assert truncated and info["steps"] == 60
    # The env's generator is the base class's, seeded by reset(seed=...).
    env.reset(seed=4)
    a = env.np_random.integers(1 << 30)
    env.reset(seed=4)
    assert env.np_random.integers(1 << 30) == a


def test_make_vec_with_the_vector_entry_point_is_the_batch(gym_stand_in):
    gym, module = gym_stand_in
    assert gym.registry[module.ENV_ID].vector_entry_point == "aif.vector:CollectReturnVectorEnv"
    envs = gym.make_vec(module.ENV_ID, num_envs=3, vectorization_mode="vector_entry_point",
                        max_steps=40, threads=2)
    assert isinstance(envs, CollectReturnVectorEnv)
    assert envs.num_envs == 3 and envs.threads == 2 and envs.batch.threads == 2
    obs, infos = envs.reset(seed=5)
    assert obs["rays"].shape == (3, 17) and list(infos["seed"]) == [5, 6, 7]
    for _ in range(40):
        obs, rewards, terminated, truncated, infos = envs.step_agent()
    assert truncated.all() and list(infos["final_info"]["steps"]) == [40] * 3
    # Registering again leaves the first registration alone.
    spec = gym.registry[module.ENV_ID]
    module.register(gym)
    assert gym.registry[module.ENV_ID] is spec


def test_a_gymnasium_without_vector_entry_points_gets_the_single_env():
    old = types.SimpleNamespace(registry={})

    def register(id, entry_point=None, **kwargs):  # gymnasium < 0.28: no such keyword
        if "vector_entry_point" in kwargs:
            raise TypeError("register() got an unexpected keyword argument 'vector_entry_point'")
        old.registry[id] = entry_point

    old.register = register
    aif.gym.register(old)
    assert old.registry == {aif.gym.ENV_ID: "aif.gym:CollectReturnEnv"}


def test_without_gymnasium_the_built_in_spaces():
    if aif.gym.HAVE_GYMNASIUM:
        pytest.skip("gymnasium is importable here: aif.gym uses it")
    env = aif.gym.CollectReturnEnv()
    assert isinstance(env, _gymlike.Env)
    assert isinstance(env.action_space, _gymlike.Discrete)
    assert isinstance(env.observation_space, _gymlike.Dict)


# -- the real package, where it is installed ---------------------------------------------------

def test_real_gymnasium_env_checker_and_make():
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env

    assert aif.gym.HAVE_GYMNASIUM and not getattr(gymnasium, "__stand_in__", False)
    env = aif.gym.CollectReturnEnv(max_steps=80)
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.action_space, gymnasium.spaces.Discrete)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    check_env(env, skip_render_check=True)
    check_env(aif.gym.CollectReturnEnv(action_type="continuous", max_steps=80),
              skip_render_check=True)

    made = gymnasium.make(aif.gym.ENV_ID, max_steps=50)
    assert made.spec.id == aif.gym.ENV_ID
    obs, info = made.reset(seed=2)
    made.action_space.seed(2)
    for _ in range(50):
        obs, reward, terminated, truncated, info = made.step(made.action_space.sample())
        if terminated or truncated:
            break
    assert truncated and "routine_steps" in info
    made.close()
    # The module:id form imports aif.gym itself.
    assert gymnasium.make("aif.gym:" + aif.gym.ENV_ID).unwrapped.action_type == "discrete"


def test_real_gymnasium_make_vec_is_the_batch():
    gymnasium = pytest.importorskip("gymnasium")
    if not hasattr(gymnasium, "make_vec") or not hasattr(gymnasium.vector, "AutoresetMode"):
        pytest.skip("gymnasium older than 1.0: no vector_entry_point mode")
    envs = gymnasium.make_vec(aif.gym.ENV_ID, num_envs=4, vectorization_mode="vector_entry_point",
                              threads=2, max_steps=30)
    assert isinstance(envs.unwrapped, CollectReturnVectorEnv) and envs.num_envs == 4
    obs, infos = envs.reset(seed=0)
    for _ in range(30):
        obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
    assert truncated.all() and envs.observation_space.contains(obs)
    envs.close()


def test_real_gymnasium_rgb_array():
    gymnasium = pytest.importorskip("gymnasium")
    if "rgb_array" not in aif.gym.RENDER_MODES:
        pytest.skip("built without the renderer")
    from gymnasium.utils.env_checker import check_env

    try:
        env = gymnasium.make(aif.gym.ENV_ID, render_mode="rgb_array", render_size=(160, 120))
        env.reset(seed=1)
    except RuntimeError as e:
        pytest.skip(f"no offscreen OpenGL here: {e}")
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    check_env(env.unwrapped)
