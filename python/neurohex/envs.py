"""neurohex.Env: the simulated AMOS-II with Gymnasium's Env API (docs/python.md, "Env").

The C++ episode loop is `neurohex._core.Env`; this class adds what Gymnasium users expect:
`reset(*, seed=None, options=None) -> (obs, info)`, observation and action spaces, metadata,
render modes, `close()`, `np_random`, `unwrapped`, `spec`, an episode-length option, a reward
hook, a normalised action mode and an explicit out-of-range rule. It subclasses `gymnasium.Env`
when gymnasium is importable and works the same without it.
"""

from __future__ import annotations

import copy
import math
import warnings

import numpy as np

from . import _core
from .spaces import HAVE_GYMNASIUM, _check_seed, box, dict_space

if HAVE_GYMNASIUM:  # pragma: no cover
    import gymnasium as _gym

    _Base = _gym.Env
else:
    _Base = object

JOINT_NAMES = list(_core.JOINT_NAMES)
SENSOR_NAMES = list(_core.OBSERVATION_NAMES)  # the 30 entries a Controller reads
_LEGS = ["R1", "R2", "R3", "L1", "L2", "L3"]

# (dict key, entry names, low, high) in observation order. The first six groups are the
# sensor frame a Controller reads; angles of hinge joints are not wrapped, so unbounded.
_INF = math.inf
OBSERVATION_GROUPS = [
    ("joint_angle_rad", JOINT_NAMES, -_INF, _INF),
    ("foot_contact", [f"contact.{leg}" for leg in _LEGS], 0.0, 1.0),
    ("range", ["range.left", "range.right"], 0.0, 1.0),
    ("roll_rad", ["roll"], -math.pi, math.pi),
    ("pitch_rad", ["pitch"], -math.pi / 2, math.pi / 2),
    ("yaw_rad", ["yaw"], -math.pi, math.pi),
    ("joint_velocity_rad_s", [f"vel.{j}" for j in JOINT_NAMES], -_INF, _INF),
    ("body_linear_velocity_m_s", ["body.vx", "body.vy", "body.vz"], -_INF, _INF),
    ("body_angular_velocity_rad_s", ["body.wx", "body.wy", "body.wz"], -_INF, _INF),
    ("body_quaternion", ["body.qw", "body.qx", "body.qy", "body.qz"], -1.0, 1.0),
    ("foot_force_n", [f"force.{leg}" for leg in _LEGS], 0.0, _INF),
]
OBSERVATION_NAMES = [n for _, names, _, _ in OBSERVATION_GROUPS for n in names]
_SCALAR_GROUPS = {"roll_rad", "pitch_rad", "yaw_rad"}
_N_SENSOR = len(SENSOR_NAMES)

ACTION_MODES = ("raw", "normalized")
OUT_OF_RANGE = ("refuse", "clamp")
OBSERVATION_MODES = ("array", "dict")
RENDER_MODES = ("rgb_array",)
RENDER_FPS = 27  # one frame per control step (1/27 s)


def progress_reward(env, obs, action, info):
    """The default reward: forward progress of the rear segment's centre of mass along world
    x during the step (m). The rewards of an episode sum to info["distance_m"]."""
    return info["progress_m"]


class EnvSpec:
    """What `neurohex.make(id)` built: the id, the keyword arguments, the episode length."""

    def __init__(self, id, kwargs, max_episode_steps):
        self.id = id
        self.entry_point = "neurohex.envs:Env"
        self.kwargs = dict(kwargs)
        self.max_episode_steps = max_episode_steps
        self.reward_threshold = None
        self.nondeterministic = False

    def make(self, **overrides):
        kwargs = {**self.kwargs, **overrides}
        return Env(**kwargs, _spec_id=self.id)

    def __repr__(self):
        return f"EnvSpec(id={self.id!r}, kwargs={self.kwargs!r})"


def _group_slices():
    out, at = {}, 0
    for key, names, _, _ in OBSERVATION_GROUPS:
        out[key] = slice(at, at + len(names))
        at += len(names)
    return out


_SLICES = _group_slices()


def observation_dict(obs):
    """The named view of an observation array: {group: array} (scalars as 0-d arrays)."""
    obs = np.asarray(obs)
    return {k: (obs[s][0].copy() if k in _SCALAR_GROUPS else obs[s].copy())
            for k, s in _SLICES.items()}


class Env(_Base):
    """The simulated AMOS-II on a terrain, in Gymnasium's convention.

    Env(scenario="flat", *, render_mode=None, max_episode_steps=None, reward="progress",
        action_mode="raw", out_of_range="refuse", observation_mode="array", gait=None,
        seed=0, controller=None, world=None, render_width=320, render_height=240,
        camera=None, **terrain)

    scenario:          flat, gap, obstacle, stairs, uneven
    render_mode:       None or "rgb_array" (render() returns an (H, W, 3) uint8 array)
    max_episode_steps: truncate after this many steps (default and maximum: the scenario's time
                       limit / (1/27 s))
    reward:            "progress" (forward progress, m) or a callable
                       reward(env, obs, action, info) -> float
    action_mode:       "raw" (19 joint targets in rad, inside the joint ranges) or "normalized"
                       ([-1, 1] per joint, mapped linearly onto the joint's range)
    out_of_range:      "refuse" (ValueError naming the joint) or "clamp" (np.clip onto the
                       action space); never silent
    observation_mode:  "array" (shape (65,), OBSERVATION_NAMES) or "dict" (OBSERVATION_GROUPS)
    changes:           body, sensor and ground changes, a list of specs in the syntax of
                       `neurohex run --change` (e.g. ["foot-gain:L1:0.5@40"]); checked by the
                       CLI's parser, with its messages; an onset after max_episode_steps is
                       refused
    The other keywords are those of neurohex._core.Env (docs/python.md).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": RENDER_FPS}

    def __init__(self, scenario="flat", *, render_mode=None, max_episode_steps=None,
                 reward="progress", action_mode="raw", out_of_range="refuse",
                 observation_mode="array", gait=None, seed=0, controller=None, world=None,
                 render_width=320, render_height=240, camera=None, changes=None, _spec_id=None,
                 **terrain):
        _choose("render_mode", render_mode, (None, *RENDER_MODES))
        _choose("action_mode", action_mode, ACTION_MODES)
        _choose("out_of_range", out_of_range, OUT_OF_RANGE)
        _choose("observation_mode", observation_mode, OBSERVATION_MODES)
        if not (reward == "progress" or callable(reward)):
            raise ValueError(f"Env: reward = {reward!r} is unknown (valid: \"progress\" or a "
                             "callable reward(env, obs, action, info) -> float)")
        seed = _check_seed(seed)
        self._kwargs = dict(scenario=scenario, render_mode=render_mode,
                            max_episode_steps=max_episode_steps, reward=reward,
                            action_mode=action_mode, out_of_range=out_of_range,
                            observation_mode=observation_mode, gait=gait, seed=seed,
                            controller=controller, world=world, render_width=render_width,
                            render_height=render_height, camera=camera, changes=changes,
                            **terrain)
        self._core = _core.Env(scenario=scenario, gait=gait, seed=seed, controller=controller,
                               world=world, render_width=render_width,
                               render_height=render_height, camera=camera, changes=changes,
                               **terrain)
        limit = round(self._core.time_limit_s / self._core.dt)
        if max_episode_steps is None:
            max_episode_steps = limit
        if (isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int)
                or not 1 <= max_episode_steps <= limit):
            raise ValueError(f"Env: max_episode_steps = {max_episode_steps!r} is outside the "
                             f"allowed range [1, {limit}] (the {scenario} scenario's time limit "
                             f"{self._core.time_limit_s:g} s at 27 steps/s)")
        self.max_episode_steps = max_episode_steps
        # as `neurohex run --steps N --change ...`: no change may begin after the episode's end
        _core._require_change_onsets_before(self._core, max_episode_steps * self._core.dt,
                                            "Env: changes")
        self.render_mode = render_mode
        self.action_mode = action_mode
        self.out_of_range = out_of_range
        self.observation_mode = observation_mode
        self.reward_fn = progress_reward if reward == "progress" else reward
        ranges = self._core.ctrl_range
        self._low, self._high = ranges[:, 0].copy(), ranges[:, 1].copy()
        if action_mode == "raw":
            self.action_space = box(self._low, self._high, dtype=np.float64)
        else:
            self.action_space = box(-np.ones(19), np.ones(19), dtype=np.float64)
        self._space_low = np.asarray(self.action_space.low, dtype=np.float64)
        self._space_high = np.asarray(self.action_space.high, dtype=np.float64)
        self.observation_space = _observation_space(observation_mode)
        self.spec = EnvSpec(_spec_id or f"Amos{scenario.capitalize()}-v0",
                            {k: v for k, v in self._kwargs.items() if k != "seed"} | {"seed": seed},
                            max_episode_steps)
        self._np_random = None
        self._np_random_seed = None
        self._steps = 0
        self._frame = None
        self._done = False
        self._closed = False

    # --- Gymnasium API -------------------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        """Starts an episode. seed: the episode seed (start pose, sensor noise, uneven height
        field); None = the previous episode's seed + 1 (the first: the constructor's seed).
        options: must be None or {} (no reset options exist). Returns (obs, info)."""
        self._require_open()
        seed = _check_seed(seed)
        if options:
            if not isinstance(options, dict):
                raise TypeError(f"Env.reset: options must be a dict or None, got "
                                f"{type(options).__name__}")
            raise ValueError(f"Env.reset: unknown options {sorted(options)} (valid: none; "
                             "terrain and episode settings are constructor keywords)")
        self._frame = self._core.reset(seed)
        self._np_random = np.random.default_rng(self._core.seed)
        self._np_random_seed = self._core.seed
        self._steps = 0
        self._done = False
        info = self._info(0.0)
        return self._observation(), info

    def step(self, action=None):
        """One control step (1/27 s). action: shape (19,) in the action mode's units; None =
        the built-in controller acts (Env(controller=...)). Returns (obs, reward, terminated,
        truncated, info)."""
        self._require_open()
        if self._done:
            raise RuntimeError("Env.step: the episode is over; call reset()")
        targets = None if action is None else self.to_radians(action)
        self._frame, progress, terminated, truncated, info = self._core.step(targets)
        self._steps += 1
        info["progress_m"] = progress
        obs = self._observation()
        if not terminated and self._steps >= self.max_episode_steps:
            truncated = True
        self._done = bool(terminated or truncated)
        reward = float(self.reward_fn(self, obs, action, info))
        return obs, reward, bool(terminated), bool(truncated), info

    def render(self):
        """The scene as an (render_height, render_width, 3) uint8 array ("rgb_array"); with
        render_mode None a warning and None, as in Gymnasium."""
        self._require_open()
        if self.render_mode is None:
            warnings.warn("Env.render: render_mode is None; build the Env with "
                          "render_mode=\"rgb_array\"", stacklevel=2)
            return None
        return self._core.render()

    def close(self):
        """Frees the simulation and the renderer; idempotent. A closed Env refuses reset/step."""
        self._core = None
        self._closed = True

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self):
        """numpy Generator seeded with the current episode's seed (reset) or the constructor's."""
        if self._np_random is None:
            self._np_random = np.random.default_rng(self._kwargs["seed"])
            self._np_random_seed = self._kwargs["seed"]
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def np_random_seed(self):
        return self._np_random_seed

    # --- save, restore, copy -------------------------------------------------------------
    def get_state(self):
        """Everything the future of this Env depends on: the MuJoCo data, the world's noise
        generator and sensor filters, the episode's metrics, a copy of the built-in controller
        (every weight, reservoir state, CPG phase and filter), np_random. set_state(state)
        makes the next steps bit-identical to those that followed get_state()."""
        self._require_open()
        py = {"steps": self._steps, "done": self._done,
              "frame": None if self._frame is None else self._frame.copy(),
              "np_random": None if self._np_random is None
              else copy.deepcopy(self._np_random.bit_generator.state),
              "np_random_seed": self._np_random_seed,
              "changes": [c["spec"] for c in self._core.changes]}
        return EnvState(self._core._get_state(), py)

    def set_state(self, state):
        """Restores a get_state() of this Env or of another Env of the same scene (scenario,
        terrain, world parameters) and version. ValueError for another scene or version;
        TypeError for something that is not an EnvState."""
        self._require_open()
        if not isinstance(state, EnvState):
            raise TypeError(f"Env.set_state: expected a neurohex.EnvState (from get_state()), "
                            f"got {type(state).__name__}")
        if state.version != _core.__version__:
            raise ValueError(f"Env.set_state: the state is of neurohex {state.version}, this is "
                             f"{_core.__version__}")
        mine = [c["spec"] for c in self._core.changes]
        if state._py.get("changes", []) != mine:
            raise ValueError(f"Env.set_state: the state is of an Env with the changes "
                             f"{state._py.get('changes', [])}, this Env has {mine}")
        self._core._set_state(state._core)
        py = state._py
        self._steps, self._done = py["steps"], py["done"]
        self._frame = None if py["frame"] is None else py["frame"].copy()
        self._np_random_seed = py["np_random_seed"]
        if py["np_random"] is None:
            self._np_random = None
        else:
            self._np_random = np.random.default_rng()
            self._np_random.bit_generator.state = copy.deepcopy(py["np_random"])

    def __deepcopy__(self, memo):
        self._require_open()
        kwargs = dict(self._kwargs)
        if isinstance(kwargs["controller"], _core.Controller):
            kwargs["controller"] = copy.deepcopy(kwargs["controller"], memo)
        other = Env(**kwargs, _spec_id=self.spec.id)
        other.set_state(self.get_state())
        memo[id(self)] = other
        return other

    def __reduce__(self):
        # The constructor's arguments (a Controller among them pickles its complete state)
        # and the complete state as bytes: the unpickled Env, built from the same arguments,
        # steps on bit for bit (its built-in controller included).
        self._require_open()
        state = self.get_state()
        return (_unpickle_env, (self._kwargs, self.spec.id, _core.__version__,
                                self._core._state_to_bytes(state._core), state._py))

    # --- actions and observations --------------------------------------------------------
    def to_radians(self, action):
        """The action (in the action mode's units) as 19 joint targets in radians, checked:
        ValueError for a wrong shape, dtype, a non-finite entry or (out_of_range="refuse") an
        entry outside the action space."""
        a = np.asarray(action)
        if a.dtype.kind not in "fiu":
            raise ValueError(f"Env.step: action: expected a float array of shape (19,), got "
                             f"dtype {a.dtype}")
        if a.shape != (19,):
            raise ValueError(f"Env.step: action: expected a float array of shape (19,), got "
                             f"shape {a.shape}")
        a = a.astype(np.float64)  # a copy: the caller's array is never changed
        lo, hi = self._space_low, self._space_high
        if not ((a >= lo) & (a <= hi)).all():  # NaN fails both comparisons
            bad = ~np.isfinite(a)
            if bad.any():
                i = int(np.argmax(bad))
                raise ValueError(f"Env.step: action[{i}] ({JOINT_NAMES[i]}) is not finite")
            if self.out_of_range == "refuse":
                i = int(np.argmax((a < lo) | (a > hi)))
                raise ValueError(
                    f"Env.step: action[{i}] ({JOINT_NAMES[i]}) = {a[i]:.6g} is outside the action "
                    f"space [{lo[i]:.6g}, {hi[i]:.6g}] ({self.action_mode}); clip it, or build "
                    "the Env with out_of_range=\"clamp\"")
            np.clip(a, lo, hi, out=a)
        if self.action_mode == "normalized":
            a = self._low + (a + 1.0) * 0.5 * (self._high - self._low)
        return a

    def from_radians(self, targets):
        """19 joint targets in radians as an action of this Env's mode (the inverse of
        to_radians, before the range check)."""
        q = np.asarray(targets, dtype=np.float64)
        if self.action_mode == "raw":
            return q.copy()
        return 2.0 * (q - self._low) / (self._high - self._low) - 1.0

    def _observation(self):
        obs = self._core._observation()
        return observation_dict(obs) if self.observation_mode == "dict" else obs

    def _info(self, progress):
        info = self._core.info
        info["progress_m"] = progress
        return info

    def _require_open(self):
        if self._closed:
            raise RuntimeError("Env: the environment is closed (close() was called)")

    # --- the C++ Env's other attributes --------------------------------------------------
    def stand_action(self):
        """The stand posture as an action of this Env's mode."""
        return self.from_radians(self._core.stand_action())

    def __getattr__(self, name):
        # qpos, qvel, body_pos, body_quat, body_names, geom_names, contacts, foot_forces,
        # ctrl_range, mjcf(), write_mjcf(), info, last_action, scenario, gait, seed, dt,
        # time_limit_s, controller, world_params: from the C++ Env.
        if name.startswith("__") or name in ("_core", "_closed"):
            raise AttributeError(name)
        if self.__dict__.get("_closed"):
            raise RuntimeError("Env: the environment is closed (close() was called)")
        core = self.__dict__.get("_core")
        if core is None:
            raise AttributeError(name)
        return getattr(core, name)

    def __repr__(self):
        return f"<neurohex.Env {self.spec.id} seed={self._kwargs['seed']}>"


class EnvState:
    """A saved Env (Env.get_state()); opaque. `steps` and `seed` say where it was taken."""

    def __init__(self, core, py, version=None):
        self._core = core
        self._py = py
        self.version = version or _core.__version__

    @property
    def steps(self):
        return self._py["steps"]

    @property
    def seed(self):
        return self._core.seed

    def __deepcopy__(self, memo):
        return self  # immutable: set_state copies from it

    def __repr__(self):
        return f"<neurohex.EnvState step {self.steps} of seed {self.seed}>"


def _unpickle_env(kwargs, spec_id, version, core_bytes, py):
    if version != _core.__version__:
        raise ValueError(f"neurohex: the pickled Env is of neurohex {version}, this is "
                         f"{_core.__version__}")
    env = Env(**kwargs, _spec_id=spec_id)
    env.set_state(EnvState(env._core._state_from_bytes(core_bytes), py, version))
    return env


def _choose(key, value, allowed):
    if value not in allowed:
        raise ValueError(f"Env: {key} = {value!r} is unknown (valid: "
                         + ", ".join(repr(a) for a in allowed) + ")")


def _observation_space(mode):
    lows = np.concatenate([np.full(len(n), lo) for _, n, lo, _ in OBSERVATION_GROUPS])
    highs = np.concatenate([np.full(len(n), hi) for _, n, _, hi in OBSERVATION_GROUPS])
    if mode == "array":
        return box(lows, highs, dtype=np.float64)
    return dict_space({
        key: box(lo, hi, shape=() if key in _SCALAR_GROUPS else (len(names),), dtype=np.float64)
        for key, names, lo, hi in OBSERVATION_GROUPS})
