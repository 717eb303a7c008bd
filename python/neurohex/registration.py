"""Environment ids: `neurohex.make("AmosGap-v0")`, and the same ids registered with gymnasium
(`gymnasium.make("neurohex/AmosGap-v0")`) when it is importable."""

from __future__ import annotations

from .envs import Env, EnvSpec
from .spaces import HAVE_GYMNASIUM

#: id -> the scenario it runs (the terrain keyword defaults are the scenario's).
ENV_IDS = {
    "AmosFlat-v0": "flat",
    "AmosGap-v0": "gap",
    "AmosObstacle-v0": "obstacle",
    "AmosStairs-v0": "stairs",
    "AmosUneven-v0": "uneven",
    "AmosCourse-v0": "course",
}

#: keyword defaults of an id (the course scenario needs a course: a preset or a YAML file).
ID_DEFAULTS = {"AmosCourse-v0": {"course": "mixed"}}


def make(env_id, **kwargs):
    """A new Env for one of ENV_IDS; keywords are Env's (render_mode, max_episode_steps,
    reward, action_mode, out_of_range, observation_mode, seed, controller, changes, terrain
    sizes, course...). AmosCourse-v0 walks the "mixed" course unless course= names another."""
    if env_id not in ENV_IDS:
        raise ValueError(f"neurohex.make: unknown environment id {env_id!r} (valid: "
                         + ", ".join(ENV_IDS) + ")")
    if "scenario" in kwargs:
        raise ValueError(f"neurohex.make: {env_id} fixes the scenario ({ENV_IDS[env_id]}); "
                         "use neurohex.Env(scenario=...) for another")
    return EnvSpec(env_id, {"scenario": ENV_IDS[env_id], **ID_DEFAULTS.get(env_id, {}), **kwargs},
                   None).make()


def _register_with_gymnasium():  # pragma: no cover - only where gymnasium is installed
    import gymnasium

    for env_id, scenario in ENV_IDS.items():
        full = f"neurohex/{env_id}"
        if full not in gymnasium.registry:
            gymnasium.register(id=full, entry_point="neurohex.envs:Env",
                               kwargs={"scenario": scenario, **ID_DEFAULTS.get(env_id, {})})


if HAVE_GYMNASIUM:  # pragma: no cover
    _register_with_gymnasium()
