"""aif.gym and aif.vector against Gymnasium itself (a dependency of the package): its env
checker, its environment-match check, make and make_vec in every vectorization mode, its
vector wrappers, and the reward and observation both envs take from one C++ definition."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.utils.env_match import check_environments_match
from gymnasium.vector import AutoresetMode
from gymnasium.wrappers import vector as vector_wrappers

import aif
import aif.gym
from aif.vector import CollectReturnVectorEnv

# Each warning of check_env that remains, and why (docs/python.md, "Gymnasium's checks").
EXPECTED_WARNINGS = (
    "maximum value is infinity",   # goal_distance and velocities have no finite bound
    "minimum value is -infinity",  # velocities
    "symmetric and normalized space",  # continuous actions are (v_cmd, omega_cmd) in m/s, rad/s
)


def checked(env, **kwargs):
    """check_env's warnings, each of them one of EXPECTED_WARNINGS."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, **kwargs)
    messages = [str(w.message) for w in caught]
    unexplained = [m for m in messages if not any(e in m for e in EXPECTED_WARNINGS)]
    assert not unexplained, unexplained
    return messages


@pytest.mark.parametrize("action_type", ["discrete", "continuous"])
def test_env_checker(action_type):
    env = gymnasium.make(aif.gym.ENV_ID, action_type=action_type, max_steps=80)
    assert isinstance(env.unwrapped, aif.gym.CollectReturnEnv)
    assert isinstance(env.unwrapped.action_space,
                      gymnasium.spaces.Discrete if action_type == "discrete" else gymnasium.spaces.Box)
    messages = checked(env.unwrapped, skip_render_check=True)
    assert any("infinity" in m for m in messages)  # the bound that is explained, still there


def test_environments_match():
    # Two envs of the same id and seed step alike, observation by observation.
    a = gymnasium.make(aif.gym.ENV_ID, max_steps=60)
    b = gymnasium.make(aif.gym.ENV_ID, max_steps=60)
    check_environments_match(a, b, num_steps=60, seed=5, skip_render=True)
    # And they can fail: another reward weight is another env.
    c = gymnasium.make(aif.gym.ENV_ID, max_steps=60, reward_weights={"progress": 2.0})
    with pytest.raises(AssertionError):
        check_environments_match(a, c, num_steps=60, seed=5, skip_render=True)


def test_make_and_the_module_id_form():
    made = gymnasium.make(aif.gym.ENV_ID, max_steps=50)
    assert made.spec.id == aif.gym.ENV_ID
    made.reset(seed=2)
    made.action_space.seed(2)
    for _ in range(50):
        *_, terminated, truncated, info = made.step(made.action_space.sample())
        if terminated or truncated:
            break
    assert truncated and "routine_steps" in info
    made.close()
    assert gymnasium.make("aif.gym:" + aif.gym.ENV_ID).unwrapped.action_type == "discrete"


def test_make_vec_vector_entry_point_is_the_native_batch():
    envs = gymnasium.make_vec(aif.gym.ENV_ID, num_envs=64, vectorization_mode="vector_entry_point")
    assert type(envs) is CollectReturnVectorEnv and envs.num_envs == 64
    assert envs.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    envs.close()


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_make_vec_sync_and_async_step_the_same_episodes(mode):
    n, steps = 3, 20
    native = gymnasium.make_vec(aif.gym.ENV_ID, num_envs=n, vectorization_mode="vector_entry_point",
                                max_steps=steps)
    other = gymnasium.make_vec(aif.gym.ENV_ID, num_envs=n, vectorization_mode=mode, max_steps=steps)
    try:
        assert other.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
        a_obs, _ = native.reset(seed=[7, 8, 9])
        b_obs, _ = other.reset(seed=[7, 8, 9])
        rng = np.random.default_rng(0)
        for _ in range(steps):
            for key in a_obs:
                np.testing.assert_array_equal(a_obs[key], b_obs[key], err_msg=key)
            actions = rng.integers(0, 9, n)
            a_obs, a_r, a_term, a_trunc, _ = native.step(actions)
            b_obs, b_r, b_term, b_trunc, _ = other.step(actions)
            np.testing.assert_array_equal(a_r, b_r)
            np.testing.assert_array_equal(a_trunc, b_trunc)
        assert a_trunc.all()
    finally:  # Gymnasium's own vector envs are no context managers
        native.close()
        other.close()


@pytest.mark.parametrize("mode", ["next_step", "same_step", "disabled"])
def test_autoreset_mode_is_declared(mode):
    with CollectReturnVectorEnv(2, autoreset_mode=mode, max_steps=5) as envs:
        assert envs.metadata["autoreset_mode"] is {"next_step": AutoresetMode.NEXT_STEP,
                                                   "same_step": AutoresetMode.SAME_STEP,
                                                   "disabled": AutoresetMode.DISABLED}[mode]
        assert envs.autoreset_mode is envs.metadata["autoreset_mode"]
    assert envs.closed


def test_context_manager_closes():
    envs = CollectReturnVectorEnv(2)
    with envs as same:
        assert same is envs
        envs.reset(seed=0)
    assert envs.closed
    with pytest.raises(RuntimeError, match="closed"):
        envs.step(np.zeros(2, dtype=np.int64))


def test_next_step_matches_gymnasiums_sync_vector_env_on_an_ending_episode():
    # Episodes of 4 steps: the step that ends returns the last observation; the next one
    # ignores the action, returns reward 0, flags False and the new episode's first obs.
    native = CollectReturnVectorEnv(2, max_steps=4)
    sync = gymnasium.vector.SyncVectorEnv(
        [lambda: aif.gym.CollectReturnEnv(max_steps=4) for _ in range(2)])
    native.reset(seed=[3, 4])
    sync.reset(seed=[3, 4])
    for step in range(6):
        actions = np.array([step % 9, (step + 2) % 9])
        a = native.step(actions)
        b = sync.step(actions)
        np.testing.assert_array_equal(a[2], b[2])
        np.testing.assert_array_equal(a[3], b[3])
        if step <= 4:  # the new episodes' seeds differ (next_episode_seed): compare until then
            np.testing.assert_array_equal(a[1], b[1])
        if step == 4:
            assert not a[1].any()  # the reset step's reward
        if step < 4:
            for key in a[0]:
                np.testing.assert_array_equal(a[0][key], b[0][key], err_msg=f"{key} step {step}")
    native.close()
    sync.close()


WRAPPERS = [
    ("FlattenObservation", lambda e: vector_wrappers.FlattenObservation(e)),
    ("NormalizeObservation", lambda e: vector_wrappers.NormalizeObservation(
        vector_wrappers.FlattenObservation(e))),
    ("NormalizeReward", lambda e: vector_wrappers.NormalizeReward(e)),
    ("RecordEpisodeStatistics", lambda e: vector_wrappers.RecordEpisodeStatistics(e)),
    ("ClipReward", lambda e: vector_wrappers.ClipReward(e, -1.0, 1.0)),
    ("TransformReward", lambda e: vector_wrappers.TransformReward(e, lambda r: 2 * r)),
    ("FilterObservation", lambda e: vector_wrappers.FilterObservation(e, ["rays", "goal_bearing"])),
    ("DtypeObservation", lambda e: vector_wrappers.DtypeObservation(
        vector_wrappers.FlattenObservation(e), np.float32)),
    ("TransformObservation", lambda e: vector_wrappers.TransformObservation(
        e, lambda o: {**o, "rays": o["rays"] * 0.5}, e.observation_space)),
    ("ClipAction", lambda e: vector_wrappers.ClipAction(e)),
    ("RescaleAction", lambda e: vector_wrappers.RescaleAction(e, -1.0, 1.0)),
    ("DictInfoToList", lambda e: vector_wrappers.DictInfoToList(e)),
]


@pytest.mark.parametrize("name,wrap", WRAPPERS, ids=[w[0] for w in WRAPPERS])
def test_vector_wrappers(name, wrap):
    continuous = name in ("ClipAction", "RescaleAction")
    envs = wrap(CollectReturnVectorEnv(4, max_steps=6,
                                       action_type="continuous" if continuous else "discrete"))
    obs, infos = envs.reset(seed=1)
    envs.action_space.seed(1)
    ended = 0
    for _ in range(8):  # past the end of the 6-step episodes, through the next-step reset
        obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
        assert envs.observation_space.contains(obs) or name == "NormalizeObservation"
        ended += int(truncated.sum())
    assert ended == 4
    if name == "RecordEpisodeStatistics":
        assert list(envs.length_queue) == [6, 6, 6, 6]
    envs.close()


def test_observation_wrappers_refuse_same_step():
    with pytest.raises(ValueError, match="NEXT_STEP or DISABLED"):
        vector_wrappers.FlattenObservation(CollectReturnVectorEnv(2, autoreset_mode="same_step"))


def test_rgb_array_single_and_vector():
    if "rgb_array" not in aif.gym.RENDER_MODES:
        pytest.skip("built without the renderer")
    try:
        env = gymnasium.make(aif.gym.ENV_ID, render_mode="rgb_array", render_size=(160, 120))
        env.reset(seed=1)
    except RuntimeError as e:
        pytest.skip(f"no offscreen OpenGL here: {e}")
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    checked(env.unwrapped)

    with CollectReturnVectorEnv(3, render_mode="rgb_array", render_size=(96, 64), max_steps=3) as envs:
        assert envs.render_mode == "rgb_array" and "rgb_array" in envs.metadata["render_modes"]
        envs.reset(seed=0)
        first = envs.render()
        assert isinstance(first, tuple) and len(first) == 3
        assert all(f.shape == (64, 96, 3) and f.dtype == np.uint8 for f in first)
        for _ in range(4):  # through the end and the restart of every episode
            envs.step(np.zeros(3, dtype=np.int64))
            frames = envs.render()
        assert len(frames) == 3 and not np.array_equal(frames[0], frames[1])
    with CollectReturnVectorEnv(3, render_mode="rgb_array", render_size=(96, 64), render_envs=1) as envs:
        envs.reset(seed=0)
        assert len(envs.render()) == 1
    assert CollectReturnVectorEnv(2).render() is None


def test_one_reward_and_observation_for_both_envs():
    # The single env's step and the batch's agree bit for bit (one C++ definition), with
    # weights other than the defaults so that every term counts.
    weights = {"progress": 3.0, "pickup": 7.0, "home": 11.0, "blocked": 0.5}
    single = aif.gym.CollectReturnEnv(reward_weights=weights, max_steps=300)
    batch = CollectReturnVectorEnv(1, reward_weights=weights, max_steps=300)
    s_obs, _ = single.reset(seed=11)
    b_obs, _ = batch.reset(seed=11)
    rng = np.random.default_rng(3)
    blocked = routine = 0
    for _ in range(300):
        for key in s_obs:
            np.testing.assert_array_equal(s_obs[key], b_obs[key][0], err_msg=key)
        a = int(rng.integers(0, 9))
        s_obs, s_r, s_term, s_trunc, s_info = single.step(a)
        b_obs, b_r, b_term, b_trunc, b_info = batch.step(np.array([a]))
        assert s_r == b_r[0] and s_info["routine"] == b_info["routine"][0]
        blocked += s_info["blocked"]
        routine += s_info["routine"]
        if s_term or s_trunc:
            break
    assert routine > 0 and single.reward_weights == weights
    assert aif.gym.REWARD_WEIGHTS == aif.CollectReturnTask.default_weights()


def test_routine_is_the_phase_flag_not_the_policy_text():
    # info["routine"] is True exactly on the steps of the routines' phases.
    env = aif.gym.CollectReturnEnv(max_steps=400)
    env.reset(seed=0)
    for _ in range(400):
        *_, terminated, truncated, info = env.step(env.action_space.sample())
        assert info["routine"] == (info["phase"] in ("grasp", "post_pickup", "escape"))
        assert info["routine"] == (":" in info["policy"])
        if terminated or truncated:
            break
