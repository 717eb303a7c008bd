"""neurohex: the C++ core of the AMOS-II hexapod project from Python and numpy.

    import neurohex
    r = neurohex.Reservoir(size=30, spectral_radius=0.95, leak=0.9, seed=1)
    pred = r.fit(U_train, D_train)          # online RLS, one step at a time
    r.learning = False
    test_pred = r.run(U_test)

    env = neurohex.Env(scenario="gap", seed=3, controller="cpg")
    obs = env.reset()
    obs, reward, terminated, truncated, info = env.step()   # the built-in CPG acts

See docs/python.md for the whole API.
"""

from ._core import (  # noqa: F401
    CONTROL_STEP_S,
    GAITS,
    JOINT_NAMES,
    OBSERVATION_NAMES,
    Controller,
    Cpg,
    Env,
    NumericalError,
    RenderError,
    Reservoir,
    SimulationError,
    gait_mi,
    nrmse,
    read_series,
    train_length,
)
from ._core import _bench_env_steps, _bench_world_steps  # noqa: F401  (docs/python.md)

__all__ = [
    "CONTROL_STEP_S",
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
    "gait_mi",
    "nrmse",
    "read_series",
    "train_length",
]
