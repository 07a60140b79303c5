"""aif.vector.CollectReturnVectorEnv: Gymnasium's vector-env API over aif.EpisodeBatch, views
without copies, the same episodes as aif.gym's CollectReturnEnv, the autoreset modes."""

import numpy as np
import pytest

import aif
from aif.gym import CollectReturnEnv
from aif.vector import AutoresetMode, CollectReturnVectorEnv

OBS_KEYS = ("goal_bearing", "goal_distance", "has_object", "rays", "velocities")


def address(a):
    return a.__array_interface__["data"][0]


def snapshot(obs):
    return {k: v.copy() for k, v in obs.items()}


def test_spaces_shapes_and_dtypes():
    envs = CollectReturnVectorEnv(num_envs=5)
    single = CollectReturnEnv()
    assert envs.num_envs == 5
    assert envs.single_observation_space == single.observation_space
    assert envs.single_action_space == single.action_space
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    obs, infos = envs.reset(seed=0)
    assert set(obs) == set(OBS_KEYS)
    assert obs["rays"].shape == (5, 17) and obs["rays"].dtype == np.float64
    assert obs["goal_bearing"].shape == (5, 1) and obs["goal_distance"].shape == (5, 1)
    assert obs["has_object"].shape == (5, 1) and obs["has_object"].dtype == np.int8
    assert obs["velocities"].shape == (5, 2)
    assert envs.observation_space.contains(obs)
    assert envs.action_space.shape == (5,) and list(envs.action_space.nvec) == [9] * 5
    assert envs.action_space.contains(envs.action_space.sample())
    assert list(infos["seed"]) == [0, 1, 2, 3, 4] and infos["_seed"].all()
    obs, rewards, terminated, truncated, infos = envs.step(np.zeros(5, dtype=np.int64))
    assert rewards.shape == (5,) and rewards.dtype == np.float64
    assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
    assert list(infos["steps"]) == [1] * 5
    assert envs.pose.shape == (5, 3)
    c = CollectReturnVectorEnv(num_envs=3, action_type="continuous")
    assert c.action_space.shape == (3, 2) and c.single_action_space.shape == (2,)
    assert c.action_space.contains(c.action_space.sample())


def test_observations_are_views_of_the_batch_that_steps_overwrite():
    envs = CollectReturnVectorEnv(num_envs=4, threads=2)
    obs0, _ = envs.reset(seed=1)
    before = snapshot(obs0)
    addresses = {k: address(v) for k, v in obs0.items()}
    assert addresses["rays"] == envs.batch._address("rays")
    assert addresses["goal_distance"] == envs.batch._address("goal_distance")
    for _ in range(3):
        obs, *_ = envs.step_agent()
        for k, v in obs.items():
            assert v is obs0[k]                      # the same arrays every step
            assert address(v) == addresses[k]        # at the same address
            assert not v.flags.owndata and not v.flags.writeable
    obs, _ = envs.reset(seed=2)
    assert all(address(v) == addresses[k] for k, v in obs.items())
    obs, *_ = envs.step(envs.action_space.sample())
    assert not np.array_equal(obs0["rays"], before["rays"])  # overwritten in place
    with pytest.raises(ValueError):
        obs0["rays"][0, 0] = 1.0                     # read-only
    # A view keeps the batch alive after the env is gone.
    rays = obs0["rays"]
    envs.close()
    del envs, obs0, obs
    assert rays.shape == (4, 17) and np.isfinite(rays).all()


@pytest.mark.parametrize("action_type", ["discrete", "continuous"])
def test_each_sub_environment_is_collect_return_env(action_type):
    n, first = 3, 5
    envs = CollectReturnVectorEnv(num_envs=n, action_type=action_type, threads=2)
    singles = [CollectReturnEnv(action_type=action_type) for _ in range(n)]
    obs, infos = envs.reset(seed=first)
    single_obs = [env.reset(seed=first + i)[0] for i, env in enumerate(singles)]
    rng = np.random.default_rng(7)
    for step in range(150):
        if action_type == "discrete":
            actions = rng.integers(0, 9, size=n)
        else:
            actions = rng.uniform([-0.5, -1.3], [1.1, 1.3], size=(n, 2))
        obs, rewards, terminated, truncated, infos = envs.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, info = env.step(actions[i])
            for k in ("rays", "has_object", "velocities", "goal_bearing"):
                assert np.array_equal(obs[k][i], o[k]), (step, i, k)
            np.testing.assert_allclose(obs["goal_distance"][i], o["goal_distance"], rtol=0, atol=1e-12)
            np.testing.assert_allclose(rewards[i], r, rtol=0, atol=1e-12)
            assert (terminated[i], truncated[i]) == (te, tr)
            assert infos["steps"][i] == info["steps"]
            assert infos["routine"][i] == info["routine"]
            assert infos["routine_steps"][i] == info["routine_steps"]
            assert infos["blocked"][i] == info["blocked"]
            assert envs.phase_names[infos["phase"][i]] == info["phase"]


def test_step_agent_is_the_agent_deciding():
    envs = CollectReturnVectorEnv(num_envs=2, threads=2)
    envs.reset(seed=[3, 8])
    episodes = [aif.Episode(aif.Config(), aif.Scene.default(), s) for s in (3, 8)]
    for ep in episodes:
        ep.calibrate()
    for _ in range(120):
        obs, rewards, terminated, truncated, infos = envs.step_agent()
        for i, ep in enumerate(episodes):
            rec = ep.step()
            assert np.array_equal(obs["rays"][i], ep.current_rays())
            assert np.array_equal(envs.pose[i], ep.plant_state[:3])
            assert infos["primitive"][i] == rec.primitive
            assert envs.phase_names[infos["phase"][i]] == rec.phase


def test_threads_do_not_change_results():
    runs = []
    for threads in (1, 2, 3):
        envs = CollectReturnVectorEnv(num_envs=5, threads=threads, max_steps=80)
        envs.reset(seed=11)
        envs.action_space.seed(4)
        trace = []
        for k in range(170):
            obs, rewards, terminated, truncated, infos = (
                envs.step_agent() if k % 2 else envs.step(envs.action_space.sample()))
            trace.append((snapshot(obs), rewards, terminated, truncated, infos["seed"]))
        runs.append(trace)
        assert envs.batch.threads == threads
    for other in runs[1:]:
        for a, b in zip(runs[0], other):
            for k in OBS_KEYS:
                assert a[0][k].tobytes() == b[0][k].tobytes()
            for x, y in zip(a[1:], b[1:]):
                assert x.tobytes() == y.tobytes()


def run_to_the_cap(envs, cap):
    envs.reset(seed=0)
    for _ in range(cap - 1):
        obs, rewards, terminated, truncated, infos = envs.step_agent()
        assert not (terminated.any() or truncated.any())
        assert "final_obs" not in infos and "reason" not in infos
    return envs.step_agent()


def test_same_step_autoreset_puts_the_last_observation_in_infos():
    cap = 30
    same = CollectReturnVectorEnv(num_envs=3, max_steps=cap, autoreset_mode="same_step")
    nxt = CollectReturnVectorEnv(num_envs=3, max_steps=cap)
    obs, rewards, terminated, truncated, infos = run_to_the_cap(same, cap)
    obs_n, rewards_n, _, truncated_n, infos_n = run_to_the_cap(nxt, cap)
    assert truncated.all() and not terminated.any() and truncated_n.all()
    assert np.array_equal(rewards, rewards_n)
    # This step's observation is the new episodes' first; infos hold the ended ones' last.
    assert infos["_final_obs"].all() and infos["final_observation"] is infos["final_obs"]
    assert infos["_final_observation"].all() and infos["_final_info"].all()
    for i in range(3):
        final = infos["final_obs"][i]
        assert set(final) == set(OBS_KEYS)
        for k in OBS_KEYS:
            assert np.array_equal(final[k], obs_n[k][i])
            assert final[k].flags.owndata             # a copy, kept across steps
    fi = infos["final_info"]
    assert list(fi["reason"]) == ["step_cap"] * 3 and not fi["success"].any()
    assert list(fi["steps"]) == [cap] * 3 and list(fi["steps"]) == [cap] * 3
    assert fi["summary"][1]["seed"] == 1 and fi["summary"][1]["steps"] == cap
    np.testing.assert_allclose(fi["episode_return"], infos_n["episode_return"])
    assert list(infos["steps"]) == [0] * 3
    assert list(infos["seed"]) == [aif.next_episode_seed(s) for s in range(3)]
    assert same.observation_space.contains(obs)


def test_next_step_autoreset_restarts_on_the_following_step():
    cap = 25
    envs = CollectReturnVectorEnv(num_envs=2, max_steps=cap, autoreset_mode="next_step")
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    obs, rewards, terminated, truncated, infos = run_to_the_cap(envs, cap)
    assert truncated.all() and list(infos["reason"]) == ["step_cap"] * 2
    assert infos["_reason"].all() and list(infos["steps"]) == [cap] * 2
    obs, rewards, terminated, truncated, infos = envs.step(np.array([0, 0]))
    assert not truncated.any() and list(rewards) == [0.0, 0.0]
    assert list(infos["steps"]) == [0, 0] and "reason" not in infos
    assert list(infos["seed"]) == [aif.next_episode_seed(0), aif.next_episode_seed(1)]


def test_disabled_autoreset_and_reset_mask():
    cap = 20
    envs = CollectReturnVectorEnv(num_envs=3, max_steps=cap, autoreset_mode="disabled")
    run_to_the_cap(envs, cap)
    frozen = envs.pose.copy()
    obs, rewards, terminated, truncated, infos = envs.step_agent()
    assert truncated.all() and not rewards.any() and np.array_equal(envs.pose, frozen)
    obs, infos = envs.reset(seed=[7, 8, 9], options={"reset_mask": np.array([False, True, False])})
    assert list(infos["seed"]) == [0, 8, 2] and list(infos["steps"]) == [cap, 0, cap]
    obs, rewards, terminated, truncated, infos = envs.step_agent()
    assert list(truncated) == [True, False, True] and list(infos["steps"]) == [cap, 1, cap]


def test_reset_seeds():
    envs = CollectReturnVectorEnv(num_envs=3)
    _, infos = envs.reset(seed=[4, None, 6])
    assert infos["seed"][0] == 4 and infos["seed"][2] == 6
    _, a = envs.reset()
    _, b = envs.reset()
    assert not np.array_equal(a["seed"], b["seed"])  # drawn from np_random
    envs.reset(seed=3)
    _, c = envs.reset()
    envs.reset(seed=3)
    _, d = envs.reset()
    assert np.array_equal(c["seed"], d["seed"])      # an int seed makes what follows repeat


def test_bad_input():
    with pytest.raises(ValueError, match="autoreset_mode"):
        CollectReturnVectorEnv(num_envs=2, autoreset_mode="sometimes")
    with pytest.raises(ValueError, match="num_envs"):
        CollectReturnVectorEnv(num_envs=0)
    with pytest.raises(ValueError, match="rays"):
        CollectReturnVectorEnv(num_envs=2, rays="fresh")
    with pytest.raises(ValueError, match="scenes"):
        CollectReturnVectorEnv(num_envs=2, scenes=[aif.Scene.default()])
    with pytest.raises(ValueError, match="voices.goal.wieght"):
        CollectReturnVectorEnv(num_envs=2, config=aif.Config().set("voices.goal.wieght", 1))
    envs = CollectReturnVectorEnv(num_envs=2)
    with pytest.raises(RuntimeError, match="reset"):
        envs.step(np.array([0, 0]))
    envs.reset(seed=0)
    before = envs.pose.copy()
    for bad in (np.array([0, 9]), np.array([-1, 0]), np.array([0.0, 1.0]), np.array([0, 1, 2]),
                [[0, 1]]):
        with pytest.raises(ValueError):
            envs.step(bad)
    with pytest.raises(ValueError, match="unknown options"):
        envs.reset(options={"calibrate": False})
    with pytest.raises(ValueError, match="reset_mask"):
        envs.reset(options={"reset_mask": np.array([1, 0])})
    with pytest.raises(ValueError, match="seed"):
        envs.reset(seed=[1, 2, 3])
    assert np.array_equal(envs.pose, before)
    c = CollectReturnVectorEnv(num_envs=2, action_type="continuous")
    c.reset(seed=0)
    with pytest.raises(ValueError):
        c.step(np.array([[0.1, np.nan], [0.0, 0.0]]))
    with pytest.raises(ValueError):
        c.step(np.zeros(2))
    envs.close()
    with pytest.raises(RuntimeError, match="closed"):
        envs.step_agent()


def test_scene_per_sub_environment():
    rooms = [aif.Scene.random(s) for s in (1, 2)]
    envs = CollectReturnVectorEnv(num_envs=2, scenes=rooms)
    envs.reset(seed=0)
    singles = [CollectReturnEnv(scene=r) for r in rooms]
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=i)
        obs = envs.batch.observation
        assert np.array_equal(obs["rays"][i], o["rays"])


def test_base_class():
    import gymnasium
    envs = CollectReturnVectorEnv(num_envs=2)
    assert isinstance(envs, gymnasium.vector.VectorEnv)
    assert isinstance(envs.action_space, gymnasium.spaces.MultiDiscrete)
    with envs:
        assert not envs.closed
    assert envs.closed


def test_advance_equals_that_many_steps_and_lists_who_ended():
    config = aif.Config().set("task.max_steps", 60)
    stepped = aif.EpisodeBatch(config, aif.Scene.default(), seeds=range(3), threads=2)
    advanced = aif.EpisodeBatch(config, aif.Scene.default(), seeds=range(3), threads=2)
    ended_by_step = []
    for _ in range(130):
        stepped.step()
        ended_by_step += [(f["slot"], f["seed"], f["steps"], f["summary"]) for f in stepped.finished]
    advanced.advance(130)
    ended = [(f["slot"], f["seed"], f["steps"], f["summary"]) for f in advanced.finished]
    assert ended == sorted(ended_by_step, key=lambda e: e[0])  # by slot, in order within one
    assert len(ended) >= 6 and all(e[2] == 60 or e[3]["success"] for e in ended)
    for k in OBS_KEYS + ("pose",):
        assert advanced.observation[k].tobytes() == stepped.observation[k].tobytes()
    for k, v in advanced.step_views.items():
        assert v.tobytes() == stepped.step_views[k].tobytes()
    with pytest.raises(ValueError, match="steps: expected an integer >= 1, got 0"):
        advanced.advance(0)
