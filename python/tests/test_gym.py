"""aif.gym.CollectReturnEnv: the Gymnasium API, episodes to the end, reproducible seeds."""

import math

import numpy as np
import pytest

import aif
from aif.gym import CollectReturnEnv


def rollout(env, seed, policy, limit=10000):
    obs, info = env.reset(seed=seed)
    env.action_space.seed(seed)
    trace = [obs]
    rewards = []
    for _ in range(limit):
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        assert env.observation_space.contains(obs)
        trace.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return trace, rewards, terminated, truncated, info
    raise AssertionError("episode did not end")


def test_spaces():
    env = CollectReturnEnv()
    assert env.action_space.n == 9
    assert env.action_space.names[0] == "forward"
    assert set(env.observation_space.keys()) == {"rays", "goal_distance", "goal_bearing",
                                                 "velocities", "has_object"}
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert obs["rays"].shape == (17,) and obs["has_object"].dtype == np.int8
    assert info["seed"] == 1 and info["steps"] == 0
    c = CollectReturnEnv(action_type="continuous")
    assert c.action_space.shape == (2,)
    assert list(c.action_space.high) == [1.0, 1.2]
    with pytest.raises(ValueError):
        CollectReturnEnv(action_type="sideways")
    with pytest.raises(ValueError, match="voices.goal.wieght"):
        CollectReturnEnv(aif.Config().set("voices.goal.wieght", 1))


def test_discrete_episode_runs_to_the_end_and_repeats():
    env = CollectReturnEnv(max_steps=400)
    policy = lambda obs: env.action_space.sample()
    a = rollout(env, 11, policy)
    b = rollout(env, 11, policy)
    _, rewards, terminated, truncated, info = a
    assert terminated or truncated
    assert info["steps"] <= 400 and (truncated == (info["reason"] == "step_cap"))
    assert a[1] == b[1] and a[2:4] == b[2:4]
    for x, y in zip(a[0], b[0]):
        for k in x:
            assert np.array_equal(x[k], y[k])
    c = rollout(env, 12, policy)
    assert c[1] != a[1]
    with pytest.raises(RuntimeError):
        env.step(0)


def test_continuous_controller_to_the_end():
    env = CollectReturnEnv(action_type="continuous",
                           reward_weights={"progress": 0.0, "pickup": 1.0, "home": 100.0,
                                           "blocked": 0.0})

    def toward_goal(obs):
        b = float(obs["goal_bearing"][0])
        return np.array([0.7 * max(0.0, math.cos(b)), 1.5 * b])

    trace, rewards, terminated, truncated, info = rollout(env, 0, toward_goal)
    assert terminated != truncated
    ep = env.episode
    assert terminated == ep.success and ep.done
    # The bonuses, once each: on the pickup step and on the step home.
    picked = ep.summary()["pickup_step"] is not None
    assert sum(rewards) == (1.0 if picked else 0.0) + (100.0 if terminated else 0.0)
    assert picked == bool(trace[-1]["has_object"][0]) or terminated


def test_reward_terms():
    env = CollectReturnEnv(reward_weights={"progress": 0.0, "pickup": 0.0, "home": 0.0,
                                           "blocked": 1.0}, routines=False)
    obs, _ = env.reset(seed=3)
    blocked = 0
    for _ in range(200):
        obs, r, term, trunc, info = env.step(0)  # forward, into whatever is ahead
        assert r == (-1.0 if info["blocked"] else 0.0)
        blocked += info["blocked"]
    assert blocked > 0
    # Progress: the drop in distance to the goal in effect at the start of the step.
    env = CollectReturnEnv(reward_weights={"progress": 1.0, "pickup": 0.0, "home": 0.0,
                                           "blocked": 0.0}, action_type="continuous")
    obs, _ = env.reset(seed=3)
    for k in range(50):
        prev = obs["goal_distance"][0]
        obs, r, *_ = env.step([0.5, 0.4 if k < 20 else 0.0])
        assert r == pytest.approx(prev - obs["goal_distance"][0], abs=1e-12)
    with pytest.raises(ValueError):
        CollectReturnEnv(reward_weights={"speed": 1.0})


def test_reset_without_seed_follows_the_first_seed():
    env = CollectReturnEnv()
    env.reset(seed=5)
    s1 = env.reset()[1]["seed"]
    env.reset(seed=5)
    s2 = env.reset()[1]["seed"]
    assert s1 == s2


def test_routines_replacing_actions_are_counted():
    """A random policy's actions are often replaced by the escape routine: info says which
    steps, and counts them."""
    env = CollectReturnEnv(max_steps=1500)
    obs, info = env.reset(seed=0)
    env.action_space.seed(0)
    assert info["routine_steps"] == 0
    replaced = 0
    for _ in range(1500):
        action = env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action)
        if info["routine"]:
            replaced += 1
            assert ":" in info["policy"]  # "<routine>:<stage>", e.g. "escape:reverse"
        else:
            assert info["policy"] == env.primitive_names[int(action)]
        assert info["routine_steps"] == replaced
        if terminated or truncated:
            break
    assert replaced > 100  # a large share (1,271 of 3,000 from seed 0: aif/gym.py)
    assert env.reset(seed=1)[1]["routine_steps"] == 0
    # Without routines the action always acts.
    env = CollectReturnEnv(routines=False, max_steps=300)
    env.reset(seed=0)
    for _ in range(300):
        *_, terminated, truncated, info = env.step(env.action_space.sample())
        assert not info["routine"]
        if terminated or truncated:
            break
    assert info["routine_steps"] == 0
