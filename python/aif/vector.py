"""N collect-and-return episodes at once, in Gymnasium's vector-env sense, stepped in C++ on a
pool of threads (aif.EpisodeBatch): ``step(actions)`` for all, ``step_agent()`` where every
episode chooses with the agent, autoreset of finished episodes with their last observation in
``infos``: a ``gymnasium.vector.VectorEnv``, also made by ``gymnasium.make_vec("aif/CollectReturn-v0",
num_envs=N, vectorization_mode="vector_entry_point")``, and a context manager (``with envs:``
closes it).

    from aif.vector import CollectReturnVectorEnv
    envs = CollectReturnVectorEnv(num_envs=64, threads=2)
    obs, infos = envs.reset(seed=0)                    # episodes 0..63 of aif.gym's seeds
    obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
    obs["rays"]                                        # (64, 17): a view, no copy

**The observation arrays are views of the batch's own buffers, not copies: the next step or
reset overwrites them in place** (the same arrays, at the same addresses, every step). Copy
what you keep (``{k: v.copy() for k, v in obs.items()}``). Rewards, terminated, truncated and
the infos are fresh arrays, as gymnasium.vector.SyncVectorEnv returns them, made in C++ in one
call per step (aif.EpisodeBatch.step_returns).

Each sub-environment is aif.gym's CollectReturnEnv: the same spaces (single_observation_space,
single_action_space), actions, reward, routines and, for the same seed and actions, the same
observations and rewards. Sub-environment i of reset(seed=s) runs the episode of seed s + i;
when it ends, the next one's seed is aif.next_episode_seed(seed) (fixed by the seed alone, so a
run repeats whatever ``threads`` is; not the seed CollectReturnEnv would draw).

Autoreset (``autoreset_mode``, in ``metadata["autoreset_mode"]``), Gymnasium's three modes:
``"next_step"`` (default, AutoresetMode.NEXT_STEP, what Gymnasium's own vector envs and wrappers
assume) returns the ended episode's last observation, reward and flags from the step that ended
it, and restarts it on the following step, which ignores that sub-environment's action and
returns the new episode's first observation, reward 0 and both flags False.
``"same_step"`` (AutoresetMode.SAME_STEP) restarts an ended episode within the step: that step
returns its reward, terminated and truncated with the new episode's first observation, and
``infos["final_obs"]`` (alias ``"final_observation"``, the name of gymnasium 0.29) holds the
ended one's last observation (an object array, None where no episode ended; ``"_final_obs"``
masks it), ``infos["final_info"]`` its info (a dict of arrays with ``"_key"`` masks, as
gymnasium 1.x batches infos); Gymnasium's vector observation wrappers refuse this mode.
``"disabled"`` never restarts: ``reset(options={"reset_mask": mask})`` restarts the masked ones.

``render_mode="rgb_array"``: ``render()`` returns a tuple of (height, width, 3) uint8 frames, one
per sub-environment as it is now (the offscreen renderer of ``aif render``), as Gymnasium's
vector envs do; ``render_envs=k`` renders only the first k (a frame costs milliseconds).
"""

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import _aif
from .gym import RENDER_MODES, CollectReturnEnv

_MODES = {"same_step": AutoresetMode.SAME_STEP, "next_step": AutoresetMode.NEXT_STEP,
          "disabled": AutoresetMode.DISABLED}
_MODE_WORDS = {mode: word for word, mode in _MODES.items()}

_OBS_KEYS = ("goal_bearing", "goal_distance", "has_object", "rays", "velocities")


class CollectReturnVectorEnv(VectorEnv):
    """num_envs of aif.gym's CollectReturnEnv stepped together in C++ (aif.EpisodeBatch).

    config, scene, action_type, routines, calibrate, reward_weights, max_steps: as for
    CollectReturnEnv (every sub-environment the same); scenes: instead of scene, a list of
    num_envs aif.Scene, one per sub-environment; threads: the threads stepping the batch (the
    results do not depend on it); autoreset_mode: "next_step" (default), "same_step",
    "disabled" or a gymnasium AutoresetMode; rays: "current" (default: fresh ranges from the
    pose after the step, as CollectReturnEnv) or "sensed" (the ranges the step itself sensed,
    with any ray faults; one fan of ray tests less per step).

    Per-step infos (arrays of num_envs, each with its "_key" mask): seed, steps,
    routine_steps, routine (a routine acted instead of the action), blocked, phase (a code:
    phase_names[code]), primitive (the primitive applied, -1 for none). An episode that ended
    adds reason, success, summary (summary.json's dict) and episode_return (the sum of its
    rewards; Gymnasium's RecordEpisodeStatistics adds "episode" with "r", "l" and "t"), with the keys above for its last step: in infos["final_info"] with same_step
    autoreset, in infos itself with the other modes.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": RENDER_MODES}

    def __init__(self, num_envs=8, config=None, scene=None, scenes=None, action_type="discrete",
                 routines=True, calibrate=True, reward_weights=None, max_steps=None, threads=1,
                 autoreset_mode="next_step", rays="current", render_mode=None,
                 render_size=(320, 240), render_camera="follow", render_envs=None):
        num_envs = int(num_envs)
        if num_envs < 1:
            raise ValueError(f"num_envs: expected an integer >= 1, got {num_envs}")
        word = _MODE_WORDS.get(autoreset_mode, autoreset_mode)
        if word not in _MODES:
            raise ValueError(f"autoreset_mode: expected one of {sorted(_MODES)}, got {autoreset_mode!r}")
        if scene is not None and scenes is not None:
            raise ValueError("scene, scenes: give one or the other")
        if scenes is not None:
            scenes = list(scenes)
            if len(scenes) != num_envs:
                raise ValueError(f"scenes: expected {num_envs} scenes (num_envs), got {len(scenes)}")
        # One sub-environment's spaces, checks and config, from the single env itself.
        single = CollectReturnEnv(config, scenes[0] if scenes else scene, action_type=action_type,
                                  routines=routines, calibrate=calibrate,
                                  reward_weights=reward_weights, max_steps=max_steps,
                                  render_mode=render_mode)
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self.render_camera = render_camera
        self.render_envs = num_envs if render_envs is None else render_envs
        if (isinstance(self.render_envs, bool) or not isinstance(self.render_envs, (int, np.integer))
                or not 1 <= self.render_envs <= num_envs):
            raise ValueError(f"render_envs: expected an integer in [1, {num_envs}], got {render_envs!r}")
        self.num_envs = num_envs
        self.config = single.config
        self.action_type = action_type
        self.routines = bool(routines)
        self.reward_weights = dict(single.reward_weights)
        self.primitive_names = list(single.primitive_names)
        self.metadata = {**type(self).metadata, "autoreset_mode": _MODES[word],
                         "render_fps": single.metadata["render_fps"]}
        self.autoreset_mode = _MODES[word]
        self.threads = int(threads)
        # The batch first: it refuses a num_envs the machine's memory cannot hold before the
        # batched spaces (two bound arrays of num_envs rows each) are made.
        self._batch = _aif.EpisodeBatch(
            self.config, scenes if scenes is not None else single.scene, list(range(num_envs)),
            threads=self.threads, auto_reset=word, calibrate=bool(calibrate),
            routines=self.routines, rays=rays, reward=self.reward_weights)
        self.single_observation_space = single.observation_space
        self.single_action_space = single.action_space
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.rays = rays
        self.phase_names = list(self._batch.phase_names)
        # The views, made once: the same arrays at every step.
        views = self._batch.observation
        self._obs = {k: views[k] for k in _OBS_KEYS}
        self.pose = views["pose"]  # (num_envs, 3) [x, y, theta], a view like the observation
        self._started = False
        self._renderers = None
        del single

    # -- Gymnasium API -------------------------------------------------------------------------

    def reset(self, *, seed=None, options=None):
        """New episodes: seed None (seeds drawn from np_random), an int s (sub-environment i
        gets s + i) or a list of num_envs ints (None entries drawn). options: {"reset_mask":
        bool array of num_envs}: only those restart (the others keep their episodes)."""
        if seed is None or isinstance(seed, (int, np.integer)):
            super().reset(seed=None if seed is None else int(seed))
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)}; expected 'reset_mask'")
        n = self.num_envs
        if seed is None:
            seeds = [None] * n
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(n)]
        else:
            seeds = list(seed)
            if len(seeds) != n:
                raise ValueError(f"reset: seed: expected {n} seeds (num_envs), got {len(seeds)}")
        seeds = [int(self.np_random.integers(2**63 - 1)) if s is None else int(s) for s in seeds]
        if mask is not None:
            mask = np.asarray(mask)
            if mask.dtype != np.bool_ or mask.shape != (n,):
                raise ValueError(f"reset: reset_mask: expected a bool array of shape ({n},), got "
                                 f"{mask.dtype} {mask.shape}")
            if not self._started and not mask.all():
                raise ValueError("reset: reset_mask: the first reset restarts every sub-environment")
            self._batch.reset(seeds, mask.tolist())
        else:
            self._batch.reset(seeds)
        self._started = True
        return dict(self._obs), self._infos()

    def step(self, actions):
        """One step of every sub-environment with its action: primitive indices (num_envs,)
        for action_type "discrete", (v_cmd, omega_cmd) rows (num_envs, 2) for "continuous"."""
        self._check_started("step")
        a = np.asarray(actions)
        n = self.num_envs
        if self.action_type == "discrete":
            if a.shape != (n,) or not np.issubdtype(a.dtype, np.integer):
                raise ValueError(f"step: expected {n} integer actions (shape ({n},)), got "
                                 f"{a.dtype} {a.shape}")
            if a.size and (a.min() < 0 or a.max() >= len(self.primitive_names)):
                raise ValueError(f"step: actions must be in [0, {len(self.primitive_names) - 1}], "
                                 f"got {a.min()} .. {a.max()}")
            self._batch.step_primitives(a.astype(np.int32, copy=False))
        else:
            a = a.astype(np.float64, copy=False)
            if a.shape != (n, 2) or not np.all(np.isfinite(a)):
                raise ValueError(f"step: expected finite (v_cmd, omega_cmd) rows, shape ({n}, 2), "
                                 f"got {a.dtype} {a.shape}")
            self._batch.step_commands(a)
        return self._results()

    def step_agent(self):
        """One step of every sub-environment, each choosing its own action with the agent (the
        planner and the routines, as aif.Episode.step); the same returns as step()."""
        self._check_started("step_agent")
        self._batch.step()
        return self._results()

    def render(self):
        """render_mode "rgb_array": a tuple of (height, width, 3) uint8 frames, one per
        sub-environment (the first render_envs), each as it is now. None without a
        render_mode."""
        if self.render_mode is None:
            return None
        self._check_started("render")
        if self._renderers is None:  # one per sub-environment: each keeps its camera
            width, height = self.render_size
            self._renderers = [_aif.Renderer(self._batch, slot=i, width=width, height=height,
                                             camera=self.render_camera)
                               for i in range(self.render_envs)]
        return tuple(r.render() for r in self._renderers)

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False

    def close_extras(self, **kwargs):
        self._renderers = None
        self._batch = None
        self._obs = None
        self.pose = None

    # -- helpers -------------------------------------------------------------------------------

    @property
    def batch(self):
        """The aif.EpisodeBatch underneath (its views: step_views, ended_views, ...)."""
        return self._batch

    def _check_started(self, what):
        if self._batch is None:
            raise RuntimeError(f"CollectReturnVectorEnv.{what}: the env is closed")
        if not self._started:
            raise RuntimeError(f"CollectReturnVectorEnv.{what}: call reset() first")

    def _results(self):
        # The rewards, flags and infos come from C++ in one call (aif._aif's batch_returns.cpp):
        # fresh arrays, and the ended episodes' final_obs / final_info, without a Python loop.
        rewards, terminated, truncated, infos = self._batch.step_returns()
        return dict(self._obs), rewards, terminated, truncated, infos

    def _infos(self):
        return self._batch.step_infos()

    def __repr__(self):
        return (f"<CollectReturnVectorEnv {self.num_envs} x {self.action_type} "
                f"routines={self.routines} threads={self.threads}>")


__all__ = ["AutoresetMode", "CollectReturnVectorEnv", "batch_space"]
