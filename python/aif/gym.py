"""A Gymnasium environment around aif.Episode: a ``gymnasium.Env`` with ``gymnasium.spaces``,
registered as ``aif/CollectReturn-v0`` when aif.gym is imported.

    import gymnasium, aif.gym                     # importing aif.gym registers the id
    env = gymnasium.make("aif/CollectReturn-v0")  # or aif.gym.CollectReturnEnv(...)
    envs = gymnasium.make_vec("aif/CollectReturn-v0", num_envs=64,  # the batch, in C++
                              vectorization_mode="vector_entry_point", threads=2)
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        if terminated or truncated:
            break

Routines act, not always the action: with ``routines=True`` (the default) the scripted grasp,
post-pickup and escape routines of the paper take over when they trigger, and the action of
that step is ignored. For a random policy that is a large share of the steps (1,271 of 3,000
steps of uniformly random primitives after reset(seed=0), all of them escape);
``info["routine"]`` says whether a routine acted this step (``info["policy"]`` names its stage,
e.g. ``"escape:reverse"``) and ``info["routine_steps"]`` counts them so far this episode.
With ``routines=False`` the action always acts; the object is then only captured by the grasp
routine, so a fully external controller cannot pick it up.

Actions: ``action_type="discrete"`` (default) takes an index into the nine motor primitives of
sec 8 (``env.primitive_names``); ``action_type="continuous"`` takes ``(v_cmd, omega_cmd)``,
clipped by the plant to ``plant.v_cmd_max`` / ``plant.omega_cmd_max``.

Observation (a dict of float64 / int8 NumPy arrays, keys sorted, fresh copies at every step):

- ``goal_bearing``, ``goal_distance``: to the current goal (the object, then home), shape (1,)
- ``has_object``: ``[1]`` once the object is held, else ``[0]``
- ``rays``: the range of every ray from the current pose (m), shape ``(sensing.rays,)``
- ``velocities``: measured ``[v, omega]`` (m/s, rad/s)

Default reward per step (weights in ``reward_weights``, see ``REWARD_WEIGHTS``; the observation
and the reward are one C++ definition, aif.CollectReturnTask, which aif.vector's batch uses too):
``progress * (d_before - d_after)`` with d the distance to the goal in effect at the start of
the step (so the switch from object to home gives no jump), ``+ pickup`` on the step the object
is captured, ``+ home`` on the step the episode succeeds, ``- blocked`` on a step the plant
refused. ``terminated`` is success (home with the object); ``truncated`` the step cap
(``task.max_steps``).

``render_mode="rgb_array"``: ``render()`` returns the current state as a (height, width, 3)
uint8 frame from the offscreen renderer of ``aif render`` (aif.Renderer: EGL, no display).
"""

import math

import gymnasium
import numpy as np
from gymnasium.spaces import Box, Dict, Discrete, MultiBinary

from . import _aif

ENV_ID = "aif/CollectReturn-v0"
"""The id of CollectReturnEnv for gymnasium.make, and of the batched
aif.vector.CollectReturnVectorEnv for gymnasium.make_vec (registered when aif.gym is imported)."""
ENTRY_POINT = "aif.gym:CollectReturnEnv"
VECTOR_ENTRY_POINT = "aif.vector:CollectReturnVectorEnv"

RENDER_MODES = ["rgb_array"] if hasattr(_aif, "Renderer") else []

REWARD_WEIGHTS = _aif.CollectReturnTask.default_weights()
"""The reward's default weights, from the C++ definition both envs use (aif.CollectReturnTask):
progress (per metre toward the current goal), pickup (once, when the object is captured), home
(once, on success), blocked (subtracted on a step the plant refused)."""

_MAX_SEED = 2**64 - 1


def _seed(seed, what):
    """An episode seed: an int in [0, 2**64 - 1] (ValueError otherwise, TypeError for a
    non-integer), the range the C++ episode takes."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"{what}: expected an integer seed, got {type(seed).__name__}")
    if not 0 <= int(seed) <= _MAX_SEED:
        raise ValueError(f"{what}: expected an integer in [0, 2**64 - 1], got {int(seed)}")
    return int(seed)


class CollectReturnEnv(gymnasium.Env):
    """Find the object, grasp it, bring it home: one aif.Episode per reset().

    config: aif.Config (default config if None); scene: aif.Scene (the default room if None);
    action_type: "discrete" (the nine primitives) or "continuous" ((v_cmd, omega_cmd));
    routines: the scripted grasp / post-pickup / escape routines take over when they trigger
    (the step's action is then ignored: info["routine"], info["routine_steps"]);
    calibrate: run the calibration routine at reset when the config enables it;
    reward_weights: overrides of REWARD_WEIGHTS; max_steps: overrides task.max_steps;
    render_mode: None or "rgb_array" (frames of aif.Renderer); render_size: (width, height) of
    the frames; render_camera: "follow", "orbit" or "top"; render_panel: the side panel of
    `aif render` in the frame; log: keep each episode's step log, so that write_outputs() can
    write it as a run folder (`aif fit` replays it to fit the controller's choices).
    """

    metadata = {"render_modes": RENDER_MODES, "render_fps": 30}

    def __init__(self, config=None, scene=None, action_type="discrete", routines=True,
                 calibrate=True, reward_weights=None, max_steps=None, render_mode=None,
                 render_size=(640, 480), render_camera="follow", render_panel=False, log=False):
        if action_type not in ("discrete", "continuous"):
            raise ValueError(f'action_type: expected "discrete" or "continuous", got "{action_type}"')
        if render_mode is not None and render_mode not in RENDER_MODES:
            if render_mode == "rgb_array":
                raise ValueError('render_mode "rgb_array": this aif was built without the renderer '
                                 "(AIF_BUILD_RENDER=OFF), so it has no aif.Renderer")
            raise ValueError(f"render_mode: expected None or one of {RENDER_MODES}, got {render_mode!r}")
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        self.render_camera = render_camera
        self.render_panel = bool(render_panel)
        self.config = config.copy() if config is not None else _aif.Config()
        if max_steps is not None:
            self.config.set("task.max_steps", int(max_steps))
        self.config.validate()
        self.scene = scene if scene is not None else _aif.Scene.default()
        self.scene.validate(self.config)
        self.action_type = action_type
        self.routines = bool(routines)
        self.calibrate = bool(calibrate)
        self.log = bool(log)
        unknown = set(reward_weights or {}) - set(REWARD_WEIGHTS)
        if unknown:
            raise ValueError(f"reward_weights: unknown terms {sorted(unknown, key=repr)}; "
                             f"expected some of {sorted(REWARD_WEIGHTS)}")
        for term, weight in (reward_weights or {}).items():
            if isinstance(weight, bool) or not isinstance(weight, (int, float, np.integer, np.floating)):
                raise TypeError(f"reward_weights: {term}: expected a number, got {type(weight).__name__}")
            if not math.isfinite(weight):
                raise ValueError(f"reward_weights: {term}: expected a finite number, got {weight!r}")
        # The C++ task checks the weights again and computes observation and reward.
        self._task = _aif.CollectReturnTask({k: float(w) for k, w in (reward_weights or {}).items()})
        self.reward_weights = self._task.weights

        # The primitives' names and the limits, from a throwaway episode's planner (no step).
        probe = _aif.Episode(self.config, self.scene, 0)
        self.primitive_names = list(probe.planner.primitive_names)
        n_rays = probe.ray_angles.shape[0]
        self.metadata = {**type(self).metadata, "render_fps": round(1.0 / probe.dt)}
        cfg = self.config.to_dict()
        v_max, w_max = cfg["plant"]["v_cmd_max"], cfg["plant"]["omega_cmd_max"]
        rng = cfg["sensing"]["range"]
        del probe

        if action_type == "discrete":
            self.action_space = Discrete(len(self.primitive_names))
            self.action_space.names = list(self.primitive_names)  # as primitive_names
        else:
            self.action_space = Box(np.array([-v_max, -w_max]), np.array([v_max, w_max]), (2,),
                                    dtype=np.float64)
        inf = np.inf
        f64 = np.float64
        self.observation_space = Dict({
            "goal_bearing": Box(-math.pi, math.pi, (1,), dtype=f64),
            "goal_distance": Box(0.0, inf, (1,), dtype=f64),
            "has_object": MultiBinary(1),
            "rays": Box(0.0, rng, (n_rays,), dtype=f64),
            "velocities": Box(-inf, inf, (2,), dtype=f64),
        })
        self.episode = None
        self._renderer = None
        self._seed = None
        self._routine_steps = 0

    # -- Gymnasium API -------------------------------------------------------------------------

    def reset(self, *, seed=None, options=None):
        """Starts a new episode. With `seed` the episode (home/object jitter, start heading)
        and the env's generator are seeded from it; without, the next seed comes from the
        generator (seeded once from entropy), so a reset(seed=s) makes what follows repeat.
        options: {"calibrate": bool} overrides the constructor's choice for this episode."""
        if seed is not None:
            seed = _seed(seed, "reset: seed")
        super().reset(seed=seed)
        if seed is not None:
            episode_seed = seed
        else:
            episode_seed = int(self.np_random.integers(2**63 - 1))
        self._seed = episode_seed
        options = dict(options or {})
        calibrate = bool(options.pop("calibrate", self.calibrate))
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)}; expected 'calibrate'")
        self.episode = _aif.Episode(self.config, self.scene, episode_seed, log=self.log)
        if calibrate and self.config.get("calibration.enabled"):
            self.episode.calibrate()
        self._routine_steps = 0
        if self.render_mode == "rgb_array":
            if self._renderer is None:
                width, height = self.render_size
                self._renderer = _aif.Renderer(self.episode, width=width, height=height,
                                               camera=self.render_camera, panel=self.render_panel)
            else:
                self._renderer.reset(self.episode)
        return self._task.observe(self.episode), self._info()

    def step(self, action):
        ep = self.episode
        if ep is None or ep.done:
            raise RuntimeError("CollectReturnEnv.step: the episode is over; call reset()")
        if self.action_type == "discrete":
            obs, reward, terminated, truncated, routine, record = self._task.step_primitive(
                ep, self._action_index(action), self.routines)
        else:
            a = np.asarray(action, dtype=np.float64).reshape(-1)
            if a.shape != (2,) or not np.all(np.isfinite(a)):
                raise ValueError(f"step: expected a finite (v_cmd, omega_cmd), got {action!r}")
            obs, reward, terminated, truncated, routine, record = self._task.step_command(
                ep, float(a[0]), float(a[1]), self.routines)
        if self._renderer is not None:
            self._renderer.record(record)
        self._routine_steps += routine
        info = {"seed": self._seed, "steps": ep.steps, "reason": ep.reason, "goal": ep.goal,
                "home": ep.home, "routine_steps": self._routine_steps, "policy": record.policy,
                "phase": record.phase, "blocked": record.blocked, "routine": routine}
        return obs, reward, terminated, truncated, info

    def render(self):
        """render_mode "rgb_array": the episode as it is now, a (height, width, 3) uint8 frame
        of the offscreen renderer (the view of `aif render`). None without a render_mode."""
        if self.render_mode is None:
            return None
        if self._renderer is None:
            raise RuntimeError("CollectReturnEnv.render: call reset() first")
        return self._renderer.render()

    def write_outputs(self, out):
        """Writes the episode so far as `aif run --out` would (aif.Episode.write_outputs): a run
        folder whose steps.csv, config.yaml, scene.yaml and summary.json let `aif fit` replay
        the actions taken and fit the voice weights that explain them. Needs log=True."""
        if self.episode is None:
            raise RuntimeError("CollectReturnEnv.write_outputs: call reset() first")
        if not self.log:
            raise RuntimeError("CollectReturnEnv.write_outputs: the env was made without log=True, "
                               "so it kept no step log to write")
        self.episode.write_outputs(str(out))

    def close(self):
        self._renderer = None
        self.episode = None

    # -- helpers -------------------------------------------------------------------------------

    def _action_index(self, action):
        """The primitive index of a discrete action: an integer (or a 0-d integer array) in
        [0, n); ValueError otherwise, as for any action outside the space."""
        n = self.action_space.n
        if isinstance(action, np.ndarray) and action.shape == () and np.issubdtype(action.dtype, np.integer):
            action = action.item()
        if isinstance(action, (int, np.integer)) and not isinstance(action, bool) and 0 <= int(action) < n:
            return int(action)
        raise ValueError(f"step: action {action!r} is not in {self.action_space}")

    def _info(self):
        ep = self.episode
        return {"seed": self._seed, "steps": ep.steps, "reason": ep.reason, "goal": ep.goal,
                "home": ep.home, "routine_steps": self._routine_steps}

    def __repr__(self):
        return f"<CollectReturnEnv {self.action_type} routines={self.routines}>"


def register():
    """Registers ENV_ID in Gymnasium (done when aif.gym is imported) with both of its entry
    points: ``gymnasium.make(ENV_ID)`` makes CollectReturnEnv, ``gymnasium.make_vec(ENV_ID,
    num_envs=N, vectorization_mode="vector_entry_point")`` the batched
    aif.vector.CollectReturnVectorEnv ("sync" and "async" wrap N CollectReturnEnv in
    Gymnasium's own vector envs). Nothing happens when the id is registered already."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point=ENTRY_POINT, vector_entry_point=VECTOR_ENTRY_POINT)


register()
