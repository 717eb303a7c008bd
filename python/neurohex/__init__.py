"""neurohex: the C++ core of the AMOS-II hexapod project from Python and numpy.

    import neurohex
    r = neurohex.Reservoir(size=30, spectral_radius=0.95, leak=0.9, seed=1)
    pred = r.fit(U_train, D_train)          # online RLS, one step at a time
    r.learning = False
    test_pred = r.run(U_test)

    env = neurohex.make("AmosGap-v0", seed=3, controller="cpg")   # Gymnasium's Env API
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step()   # the built-in CPG acts

See docs/python.md for the whole API.
"""

from ._core import (  # noqa: F401
    CONTROL_STEP_S,
    GAITS,
    JOINT_NAMES,
    MUJOCO_VERSION,
    Controller,
    Cpg,
    NumericalError,
    RenderError,
    Reservoir,
    SUMMARY_FIELDS,
    SimulationError,
    gait_mi,
    nrmse,
    read_series,
    train_length,
)
from ._core import __version__  # noqa: F401
from ._core import _bench_env_steps, _bench_world_steps  # noqa: F401  (docs/python.md)
from . import spaces  # noqa: F401
from .envs import (  # noqa: F401
    OBSERVATION_GROUPS,
    OBSERVATION_NAMES,
    SENSOR_NAMES,
    Env,
    EnvSpec,
    EnvState,
    observation_dict,
    progress_reward,
)
from .registration import ENV_IDS, make  # noqa: F401

__all__ = [
    "__version__",
    "CONTROL_STEP_S",
    "ENV_IDS",
    "EnvSpec",
    "EnvState",
    "MUJOCO_VERSION",
    "OBSERVATION_GROUPS",
    "SENSOR_NAMES",
    "make",
    "observation_dict",
    "progress_reward",
    "spaces",
    "GAITS",
    "JOINT_NAMES",
    "OBSERVATION_NAMES",
    "Controller",
    "Cpg",
    "Env",
    "NumericalError",
    "RenderError",
    "Reservoir",
    "SimulationError",
    "SUMMARY_FIELDS",
    "gait_mi",
    "nrmse",
    "read_series",
    "train_length",
]

