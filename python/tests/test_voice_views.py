"""What a Python voice receives stays safe after the call: the rollout and the context are
copies (the planner reuses its rollouts, and the context is a local of the planning step), and
the belief keeps its episode alive, so a voice that keeps any of them never reads freed memory."""

import gc
import weakref

import numpy as np

import aif


def test_kept_rollout_and_context_are_copies(planned_step):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    kept = []

    def keep(rollout, belief, context):
        kept.append((rollout, context))
        return 0.0

    ep.planner.add_voice("keep", 1.0, keep)
    planned_step(ep)
    calls = list(kept)
    kept.clear()
    rollouts = [r for r, _ in calls[-9:]]
    # Snapshots now, while they must equal what the planner has.
    states = [r.states.copy() for r in rollouts]
    for r, s in zip(rollouts, states):
        assert np.array_equal(s, ep.planner.rollouts[r.primitive])
    context = calls[-1][1]
    rays, goal = context.rays.copy(), context.goal
    distance, bearing = context.goal_distance, context.goal_bearing
    assert np.array_equal(rays, ep.rays)

    # The planner rolls out again and the planning step's locals are gone: the kept objects
    # still read what they read during the call.
    for _ in range(20):
        ep.step()
    assert any(not np.array_equal(ep.planner.rollouts[r.primitive], s)
               for r, s in zip(rollouts, states))  # the planner's memory did change
    for r, s in zip(rollouts, states):
        assert np.array_equal(r.states, s)
        assert np.array_equal(r.poses, s[:, :3])
    assert np.array_equal(context.rays, rays)
    assert context.goal == goal
    assert (context.goal_distance, context.goal_bearing) == (distance, bearing)


def test_kept_belief_keeps_the_episode_alive(planned_step):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    kept = []

    def keep(rollout, belief):
        if not kept:
            kept.append((belief, belief.occupancy))
        return 0.0

    ep.planner.add_voice("keep", 1.0, keep)
    planned_step(ep)
    # Out of the voice's reach (a voice holding them would be a cycle through C++).
    belief, occupancy = kept.pop()
    snapshot = ep.occupancy.copy()
    alive = weakref.ref(ep)
    del ep
    gc.collect()
    assert alive() is not None  # kept alive by the belief, not freed under it
    assert np.array_equal(occupancy, snapshot)
    assert np.array_equal(belief.occupancy, snapshot)
    del belief, occupancy
    gc.collect()
    assert alive() is None  # and freed once nothing needs it
