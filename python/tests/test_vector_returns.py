"""aif.vector's step returns, built in C++ (aif.EpisodeBatch.step_returns / step_infos), against
the NumPy construction they replaced (kept here as the reference, reading the batch's views):
the same keys in the same order, the same types, dtypes, shapes and bytes, the same sharing of
the "_key" masks, in the three autoreset modes, with episodes ending at different steps."""

import numpy as np
import pytest

from aif.vector import CollectReturnVectorEnv

INFO_KEYS = ("seed", "steps", "routine_steps", "routine", "blocked", "phase", "primitive")
OBS_KEYS = ("goal_bearing", "goal_distance", "has_object", "rays", "velocities")


def reference_infos(batch):
    s = batch.step_views
    everywhere = np.ones(len(batch), dtype=np.bool_)
    infos = {}
    for k in INFO_KEYS:
        infos[k] = s[k].copy()
        infos["_" + k] = everywhere
    return infos


def reference_returns(batch, same_step):
    """What CollectReturnVectorEnv._results built in Python before the C++ call."""
    s, e, ended_obs = batch.step_views, batch.ended_views, batch.ended_observation
    infos = reference_infos(batch)
    where = np.flatnonzero(e["ended"])
    if where.size:
        n = len(batch)
        mask = np.zeros(n, dtype=np.bool_)
        mask[where] = True
        info = {}
        for k in INFO_KEYS:
            info[k] = np.where(mask, e[k], np.zeros((), dtype=e[k].dtype))
            info["_" + k] = mask
        reason = np.full(n, None, dtype=object)
        summary = np.full(n, None, dtype=object)
        success = np.zeros(n, dtype=np.bool_)
        for i in where:
            summary[i] = batch.ended_summary(int(i))
            reason[i] = summary[i]["reason"]
            success[i] = summary[i]["success"]
        info.update(reason=reason, _reason=mask, success=success, _success=mask,
                    summary=summary, _summary=mask,
                    episode_return=np.where(mask, e["episode_return"], 0.0),
                    _episode_return=mask)
        if same_step:
            final_obs = np.full(n, None, dtype=object)
            for i in where:
                final_obs[i] = {k: ended_obs[k][i].copy() for k in OBS_KEYS}
            infos.update(final_obs=final_obs, _final_obs=mask, final_observation=final_obs,
                         _final_observation=mask, final_info=info, _final_info=mask)
        else:
            for k in ("reason", "_reason", "success", "_success", "summary", "_summary",
                      "episode_return", "_episode_return"):
                infos[k] = info[k]
    return (s["reward"].copy(), s["terminated"].copy(), s["truncated"].copy(), infos)


def assert_same(a, b, where="returns"):
    assert type(a) is type(b), (where, type(a), type(b))
    if isinstance(a, dict):
        assert list(a) == list(b), (where, list(a), list(b))
        for k in a:
            assert_same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{where}[{i}]")
    elif isinstance(a, np.ndarray):
        assert (a.dtype, a.shape) == (b.dtype, b.shape), (where, a.dtype, b.dtype, a.shape, b.shape)
        assert a.flags.owndata and a.flags.writeable, where  # fresh arrays, as before
        if a.dtype == object:
            for i, (x, y) in enumerate(zip(a, b)):
                assert_same(x, y, f"{where}[{i}]")
        else:
            assert a.tobytes() == b.tobytes(), where
    else:
        assert a == b, (where, a, b)


def masks_shared(infos):
    """Which "_key" entries are the very same array object (the reference shares one)."""
    keys = [k for k in infos if k.startswith("_")]
    return [[j for j in keys if infos[j] is infos[k]] for k in keys]


@pytest.mark.parametrize("mode", ["same_step", "next_step", "disabled"])
def test_step_returns_equal_the_python_construction(mode):
    envs = CollectReturnVectorEnv(num_envs=5, max_steps=45, autoreset_mode=mode, threads=2)
    _, infos = envs.reset(seed=3)
    assert_same(infos, reference_infos(envs.batch), "reset infos")
    envs.action_space.seed(1)
    endings = 0
    for k in range(140):
        got = (envs.step_agent() if k % 3 else envs.step(envs.action_space.sample()))[1:]
        want = reference_returns(envs.batch, mode == "same_step")
        assert_same(got, want, f"step {k}")
        assert masks_shared(got[3]) == masks_shared(want[3]), k
        if "final_info" in got[3]:
            assert masks_shared(got[3]["final_info"]) == masks_shared(want[3]["final_info"])
        endings += int(envs.batch.ended_views["ended"].sum())
    assert endings >= 5  # every slot ended at least once (the step cap), some not all at once


def test_returns_are_fresh_each_step():
    envs = CollectReturnVectorEnv(num_envs=3)
    envs.reset(seed=0)
    _, r1, t1, _, i1 = envs.step_agent()
    _, r2, t2, _, i2 = envs.step_agent()
    assert r1 is not r2 and not np.shares_memory(r1, r2)
    assert list(i1["steps"]) == [1, 1, 1] and list(i2["steps"]) == [2, 2, 2]
