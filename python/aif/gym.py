"""A Gymnasium-style environment around aif.Episode, written to Gymnasium's conventions without
depending on the package.

    from aif.gym import CollectReturnEnv
    env = CollectReturnEnv()                      # discrete: the nine primitives
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        if terminated or truncated:
            break

Actions: ``action_type="discrete"`` (default) takes an index into the nine motor primitives of
sec 8 (``env.action_space.names``); ``action_type="continuous"`` takes ``(v_cmd, omega_cmd)``,
clipped by the plant to ``plant.v_cmd_max`` / ``plant.omega_cmd_max``.

Observation (a dict of float64 / int8 NumPy arrays, fresh copies at every step):

- ``rays``: the range of every ray from the current pose (m), shape ``(sensing.rays,)``
- ``goal_distance``, ``goal_bearing``: to the current goal (the object, then home), shape (1,)
- ``velocities``: measured ``[v, omega]`` (m/s, rad/s)
- ``has_object``: ``[1]`` once the object is held, else ``[0]``

Default reward per step (weights in ``reward_weights``, see ``REWARD_WEIGHTS``):
``progress * (d_before - d_after)`` with d the distance to the goal in effect at the start of
the step (so the switch from object to home gives no jump), ``+ pickup`` on the step the object
is captured, ``+ home`` on the step the episode succeeds, ``- blocked`` on a step the plant
refused. ``terminated`` is success (home with the object); ``truncated`` the step cap
(``task.max_steps``).

The scripted grasp, post-pickup and escape routines of the paper stay on (``routines=True``):
when they trigger they act instead of the action, and ``info["policy"]`` names the routine
stage (e.g. ``"grasp:reach"``). With ``routines=False`` the action always acts; the object is
then only captured by the grasp routine, so a fully external controller cannot pick it up.
"""

import math

import numpy as np

from . import _aif

REWARD_WEIGHTS = {
    "progress": 1.0,  # per metre of progress toward the current goal
    "pickup": 5.0,    # once, on the step the object is captured
    "home": 10.0,     # once, on the step the robot is home with the object
    "blocked": 0.1,   # per step the plant refused the motion
}


class Space:
    """Base of the small Gymnasium-like spaces: shape, dtype, sample(), contains(), seed()."""

    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape) if shape is not None else None
        self.dtype = np.dtype(dtype) if dtype is not None else None
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """{start, ..., start + n - 1}; ``names`` labels the elements."""

    def __init__(self, n, start=0, names=None, seed=None):
        super().__init__((), np.int64, seed)
        self.n = int(n)
        self.start = int(start)
        self.names = list(names) if names is not None else None

    def sample(self):
        return int(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == () and
                                                 np.issubdtype(x.dtype, np.integer)):
            return self.start <= int(x) < self.start + self.n
        return False

    def __repr__(self):
        return f"Discrete({self.n})"


class Box(Space):
    """Boxes [low, high] of a fixed shape."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        low = np.asarray(low, dtype=dtype)
        high = np.asarray(high, dtype=dtype)
        shape = tuple(shape) if shape is not None else np.broadcast(low, high).shape
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(low, shape).copy()
        self.high = np.broadcast_to(high, shape).copy()

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        if np.issubdtype(self.dtype, np.integer):
            return self.np_random.integers(low, high + 1, size=self.shape).astype(self.dtype)
        return self.np_random.uniform(low, high, size=self.shape).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and bool(np.all(x >= self.low)) and
                bool(np.all(x <= self.high)))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


class MultiBinary(Box):
    """n flags in {0, 1} (int8)."""

    def __init__(self, n, seed=None):
        super().__init__(0, 1, (int(n),), np.int8, seed)
        self.n = int(n)

    def __repr__(self):
        return f"MultiBinary({self.n})"


class Dict(Space):
    """A dict of named spaces."""

    def __init__(self, spaces, seed=None):
        super().__init__(None, None, None)
        self.spaces = dict(spaces)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        seeds = np.random.SeedSequence(seed).spawn(len(self.spaces))
        for space, s in zip(self.spaces.values(), seeds):
            space.seed(int(s.generate_state(1)[0]))
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys() and
                all(self.spaces[k].contains(v) for k, v in x.items()))

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v}" for k, v in self.spaces.items()) + ")"


def _wrap(a):
    """Wraps an angle to [-pi, pi), like the library's wrap_angle."""
    if -math.pi <= a < math.pi:
        return a
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a < 0.0:
        a += 2.0 * math.pi
    return a - math.pi


class CollectReturnEnv:
    """Find the object, grasp it, bring it home: one aif.Episode per reset().

    config: aif.Config (default config if None); scene: aif.Scene (the default room if None);
    action_type: "discrete" (the nine primitives) or "continuous" ((v_cmd, omega_cmd));
    routines: the scripted grasp / post-pickup / escape routines take over when they trigger;
    calibrate: run the calibration routine at reset when the config enables it;
    reward_weights: overrides of REWARD_WEIGHTS; max_steps: overrides task.max_steps.
    """

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def __init__(self, config=None, scene=None, action_type="discrete", routines=True,
                 calibrate=True, reward_weights=None, max_steps=None):
        if action_type not in ("discrete", "continuous"):
            raise ValueError(f'action_type: expected "discrete" or "continuous", got "{action_type}"')
        self.config = config.copy() if config is not None else _aif.Config()
        if max_steps is not None:
            self.config.set("task.max_steps", int(max_steps))
        self.config.validate()
        self.scene = scene if scene is not None else _aif.Scene.default()
        self.scene.validate(self.config)
        self.action_type = action_type
        self.routines = bool(routines)
        self.calibrate = bool(calibrate)
        unknown = set(reward_weights or {}) - set(REWARD_WEIGHTS)
        if unknown:
            raise ValueError(f"reward_weights: unknown terms {sorted(unknown)}; "
                             f"expected some of {sorted(REWARD_WEIGHTS)}")
        self.reward_weights = {**REWARD_WEIGHTS, **(reward_weights or {})}

        # The primitives' names and the limits, from a throwaway episode's planner (no step).
        probe = _aif.Episode(self.config, self.scene, 0)
        self.primitive_names = list(probe.planner.primitive_names)
        n_rays = probe.ray_angles.shape[0]
        cfg = self.config.to_dict()
        v_max, w_max = cfg["plant"]["v_cmd_max"], cfg["plant"]["omega_cmd_max"]
        rng = cfg["sensing"]["range"]
        del probe

        if action_type == "discrete":
            self.action_space = Discrete(len(self.primitive_names), names=self.primitive_names)
        else:
            self.action_space = Box([-v_max, -w_max], [v_max, w_max], (2,))
        inf = np.inf
        self.observation_space = Dict({
            "rays": Box(0.0, rng, (n_rays,)),
            "goal_distance": Box(0.0, inf, (1,)),
            "goal_bearing": Box(-math.pi, math.pi, (1,)),
            "velocities": Box(-inf, inf, (2,)),
            "has_object": MultiBinary(1),
        })
        self.episode = None
        self._np_random = None
        self._seed = None

    # -- Gymnasium API -------------------------------------------------------------------------

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def reset(self, seed=None, options=None):
        """Starts a new episode. With `seed` the episode (home/object jitter, start heading)
        and the env's generator are seeded from it; without, the next seed comes from the
        generator (seeded once from entropy), so a reset(seed=s) makes what follows repeat.
        options: {"calibrate": bool} overrides the constructor's choice for this episode."""
        if seed is not None:
            self._np_random = np.random.default_rng(seed)
            episode_seed = int(seed)
        else:
            episode_seed = int(self.np_random.integers(2**63 - 1))
        self._seed = episode_seed
        options = dict(options or {})
        calibrate = bool(options.pop("calibrate", self.calibrate))
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)}; expected 'calibrate'")
        self.episode = _aif.Episode(self.config, self.scene, episode_seed)
        if calibrate and self.config.get("calibration.enabled"):
            self.episode.calibrate()
        return self._observe(), self._info(None)

    def step(self, action):
        ep = self.episode
        if ep is None or ep.done:
            raise RuntimeError("CollectReturnEnv.step: the episode is over; call reset()")
        goal = ep.goal
        d_before = math.hypot(goal[0] - ep.plant_state[0], goal[1] - ep.plant_state[1])
        had_object = ep.has_object
        if self.action_type == "discrete":
            if not self.action_space.contains(action):
                raise ValueError(f"step: action {action!r} is not in {self.action_space}")
            record = ep.step_primitive(self.primitive_names[int(action)], self.routines)
        else:
            a = np.asarray(action, dtype=np.float64).reshape(-1)
            if a.shape != (2,) or not np.all(np.isfinite(a)):
                raise ValueError(f"step: expected a finite (v_cmd, omega_cmd), got {action!r}")
            record = ep.step_with(float(a[0]), float(a[1]), self.routines)
        d_after = math.hypot(goal[0] - ep.plant_state[0], goal[1] - ep.plant_state[1])

        w = self.reward_weights
        reward = w["progress"] * (d_before - d_after)
        if ep.has_object and not had_object:
            reward += w["pickup"]
        if ep.success:
            reward += w["home"]
        if record.blocked:
            reward -= w["blocked"]
        terminated = bool(ep.success)
        truncated = bool(ep.done and not ep.success)
        return self._observe(), float(reward), terminated, truncated, self._info(record)

    def render(self):
        return None

    def close(self):
        self.episode = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # -- helpers -------------------------------------------------------------------------------

    def _observe(self):
        ep = self.episode
        s = ep.plant_state
        goal = ep.goal
        dx, dy = goal[0] - s[0], goal[1] - s[1]
        return {
            "rays": ep.current_rays(),
            "goal_distance": np.array([math.hypot(dx, dy)]),
            "goal_bearing": np.array([_wrap(math.atan2(dy, dx) - s[2])]),
            "velocities": np.array([s[3], s[4]]),
            "has_object": np.array([1 if ep.has_object else 0], dtype=np.int8),
        }

    def _info(self, record):
        ep = self.episode
        info = {"seed": self._seed, "steps": ep.steps, "reason": ep.reason, "goal": ep.goal,
                "home": ep.home}
        if record is not None:
            info.update(policy=record.policy, phase=record.phase, blocked=record.blocked,
                        routine=":" in record.policy)
        return info

    def __repr__(self):
        return f"<CollectReturnEnv {self.action_type} routines={self.routines}>"
