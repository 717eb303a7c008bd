"""Gymnasium's environment-checker rules, written out (gymnasium is not installable on Debian 12),
for every environment id; gymnasium's own check_env too when it is importable. Also the spaces,
the options (episode length, reward hook, action modes, out-of-range rule, dict observations)
and the bad inputs."""

import inspect
import math
import warnings

import numpy as np
import pytest

import neurohex
from neurohex import spaces

IDS = list(neurohex.ENV_IDS)


def rgb_or_skip(env):
    try:
        return env.render()
    except neurohex.RenderError as e:
        pytest.skip(f"no EGL here: {e}")


@pytest.mark.parametrize("env_id", IDS)
def test_env_checker_rules(env_id):
    env = neurohex.make(env_id, render_mode="rgb_array", render_width=32, render_height=24)
    # the class: metadata, spaces, spec, unwrapped
    assert env.metadata["render_fps"] == 27 and env.metadata["render_modes"] == ["rgb_array"]
    assert env.render_mode == "rgb_array"
    assert env.spec.id == env_id and env.unwrapped is env
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.shape == (65,) and obs_space.dtype == np.float64
    assert act_space.shape == (19,) and act_space.dtype == np.float64
    assert np.all(np.isfinite(act_space.low)) and np.all(act_space.low < act_space.high)
    # signatures: reset(*, seed=None, options=None), step(action)
    sig = inspect.signature(env.reset)
    for name in ("seed", "options"):
        p = sig.parameters[name]
        assert p.kind is inspect.Parameter.KEYWORD_ONLY and p.default is None
    assert list(inspect.signature(env.step).parameters) == ["action"]
    # reset returns (obs, info); obs inside the space with its dtype and shape; info a dict
    out = env.reset(seed=11)
    assert isinstance(out, tuple) and len(out) == 2
    obs, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == obs_space.dtype
    assert obs.shape == obs_space.shape and obs_space.contains(obs)
    assert isinstance(info, dict)
    assert isinstance(env.np_random, np.random.Generator)
    # reset(seed=s) is deterministic, and so is the np_random it seeds
    draw = env.np_random.random()
    obs2, _ = env.reset(seed=11)
    np.testing.assert_array_equal(obs, obs2)
    assert env.np_random.random() == draw
    # action_space.sample() is accepted; step returns the 5-tuple of the right types
    act_space.seed(5)
    for _ in range(3):
        result = env.step(act_space.sample())
        assert isinstance(result, tuple) and len(result) == 5
        obs, reward, terminated, truncated, info = result
        assert obs.dtype == obs_space.dtype and obs_space.contains(obs), env_id
        assert isinstance(reward, float) and math.isfinite(reward)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert isinstance(info, dict)
    # render() is an (H, W, 3) uint8 array; close() is idempotent
    img = rgb_or_skip(env)
    assert isinstance(img, np.ndarray) and img.shape == (24, 32, 3) and img.dtype == np.uint8
    env.close()
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()


def test_gymnasium_check_env_when_importable():
    gymnasium = pytest.importorskip("gymnasium")  # not on Debian 12: skipped there
    from gymnasium.utils.env_checker import check_env

    for env_id in IDS:
        check_env(gymnasium.make(f"neurohex/{env_id}").unwrapped, skip_render_check=True)


def test_render_mode_none_warns_and_returns_none():
    env = neurohex.make("AmosFlat-v0")
    env.reset()
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None


def test_box_space():
    b = spaces.Box(-1.0, 2.0, shape=(3,), seed=4)
    s = b.sample()
    assert s.shape == (3,) and b.contains(s) and s in b
    assert not b.contains(np.array([0.0, 0.0, 3.0])) and not b.contains(np.zeros(2))
    assert not b.contains(np.zeros(3, dtype=complex))
    b.seed(4)
    np.testing.assert_array_equal(b.sample(), s)
    u = spaces.Box(np.array([0.0, -np.inf]), np.array([np.inf, np.inf]))
    assert u.contains(u.sample())
    with pytest.raises(ValueError, match="low"):
        spaces.Box(1.0, 0.0, shape=(2,))
    with pytest.raises(TypeError):
        b.seed(1.5)


def test_observation_content_and_dict_mode():
    env = neurohex.Env(scenario="flat", seed=2, controller="cpg", observation_mode="dict")
    obs, _ = env.reset()
    assert env.observation_space.contains(obs)
    assert list(obs) == [g for g, *_ in neurohex.OBSERVATION_GROUPS]
    # standing: every foot loaded, the body quaternion a unit quaternion
    assert obs["foot_force_n"].min() > 0.0
    assert np.linalg.norm(obs["body_quaternion"]) == pytest.approx(1.0, abs=1e-9)
    angles, vels = [], []
    for _ in range(60):
        obs, *_ = env.step()
        assert env.observation_space.contains(obs)
        angles.append(obs["joint_angle_rad"])
        vels.append(obs["joint_velocity_rad_s"])
    angles, vels = np.array(angles), np.array(vels)
    # the joint velocities are those of the joint angles: the change of an angle over a step
    # is the mean of the velocities at its ends (trapezoid rule), up to the servo's jerks
    diff = np.diff(angles, axis=0) / env.dt
    assert np.abs(diff).max() > 0.5  # the legs move
    trapezoid = 0.5 * (vels[1:] + vels[:-1])
    assert np.corrcoef(diff.ravel(), trapezoid.ravel())[0, 1] > 0.95
    # the dict and the array modes carry the same numbers; a Controller reads either
    arr = neurohex.Env(scenario="flat", seed=2, controller="cpg")
    a_obs, _ = arr.reset()
    for _ in range(60):
        a_obs, *_ = arr.step()
    np.testing.assert_array_equal(neurohex.observation_dict(a_obs)["joint_angle_rad"],
                                  obs["joint_angle_rad"])
    ctl_a, ctl_b = (neurohex.Controller(gait="tetrapod", seed=1) for _ in range(2))
    np.testing.assert_array_equal(ctl_a.step(a_obs), ctl_b.step(obs))


def test_foot_forces_carry_the_weight_and_mujoco_access():
    env = neurohex.Env(scenario="gap", seed=1)
    obs, _ = env.reset()
    forces = obs[-6:]
    np.testing.assert_array_equal(forces, env.foot_forces)
    # standing after the settling: the six feet carry the robot's weight m·g
    assert forces.sum() == pytest.approx(env.mass_kg * 9.81, rel=0.05)
    assert env.qpos.shape == (26,) and env.qvel.shape == (25,)
    assert env.qpos[2] > 0.0  # the rear segment above the ground
    names = env.body_names
    assert names[1] == "rear" and env.body_pos.shape == (len(names), 3)
    np.testing.assert_allclose(np.linalg.norm(env.body_quat, axis=1), 1.0, atol=1e-9)
    c = env.contacts
    assert len(c["geom1"]) >= 6 and c["force"].shape == (len(c["geom1"]), 6)
    feet = {env.geom_names[g] for g in c["geom2"]} | {env.geom_names[g] for g in c["geom1"]}
    assert {f"{leg}_foot" for leg in ("R1", "R2", "R3", "L1", "L2", "L3")} <= feet
    assert np.all(c["force"][:, 0] >= 0.0)  # normal forces push
    assert "<keyframe>" in env.mjcf() and "<mujoco" in env.mjcf()


def test_action_modes_and_out_of_range():
    raw = neurohex.Env(seed=1)
    norm = neurohex.Env(seed=1, action_mode="normalized")
    assert np.all(norm.action_space.low == -1.0) and np.all(norm.action_space.high == 1.0)
    for env in (raw, norm):
        env.reset()
    lo, hi = raw.action_space.low, raw.action_space.high
    norm.step(-np.ones(19))
    np.testing.assert_array_equal(norm.last_action, lo)
    norm.step(np.ones(19))
    np.testing.assert_allclose(norm.last_action, hi, rtol=0, atol=1e-15)
    np.testing.assert_allclose(norm.to_radians(norm.from_radians(raw.stand_action())),
                               raw.stand_action(), atol=1e-15)
    # refuse (the default) names the joint, the value and the range; clamp is explicit
    too_far = raw.stand_action()
    too_far[7] = hi[7] + 0.5
    with pytest.raises(ValueError, match=r"action\[7\] \(R3.CTr\).*outside the action space"):
        raw.step(too_far)
    with pytest.raises(ValueError, match="outside"):
        norm.step(np.full(19, 1.5))
    clamp = neurohex.Env(seed=1, out_of_range="clamp")
    clamp.reset()
    clamp.step(np.full(19, 1e6))
    np.testing.assert_array_equal(clamp.last_action, hi)


def test_max_episode_steps_and_reward_hook():
    seen = []

    def double_progress(env, obs, action, info):
        seen.append(action)
        return 2.0 * info["progress_m"]

    env = neurohex.make("AmosFlat-v0", controller="cpg", max_episode_steps=40,
                        reward=double_progress)
    env.reset(seed=3)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step()
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert truncated and steps == 40 and len(seen) == 40 and seen[0] is None
    assert total == pytest.approx(2.0 * info["distance_m"], abs=1e-12)
    with pytest.raises(RuntimeError, match="over"):
        env.step()
    assert env.spec.max_episode_steps == 40


@pytest.mark.parametrize("seed, error, words", [
    (-1, ValueError, ["-1", "[0, 2**64)"]),
    (2**64, ValueError, ["2**64"]),
    (4.0, TypeError, ["int", "float"]),
    ("3", TypeError, ["int", "str"]),
    (True, TypeError, ["int", "bool"]),
])
def test_bad_seed(seed, error, words):
    env = neurohex.make("AmosFlat-v0")
    with pytest.raises(error) as e:
        env.reset(seed=seed)
    for w in words:
        assert w in str(e.value)
    with pytest.raises(error):
        neurohex.make("AmosFlat-v0", seed=seed)


def test_bad_inputs():
    with pytest.raises(ValueError, match="AmosGap-v0.*AmosUneven-v0"):
        neurohex.make("AmosMoon-v0")
    with pytest.raises(ValueError, match="unknown options"):
        neurohex.make("AmosFlat-v0").reset(options={"gap_width_m": 0.2})
    with pytest.raises(ValueError, match="render_mode.*rgb_array"):
        neurohex.make("AmosFlat-v0", render_mode="human")
    with pytest.raises(ValueError, match="action_mode"):
        neurohex.make("AmosFlat-v0", action_mode="degrees")
    with pytest.raises(ValueError, match=r"max_episode_steps.*\[1, 810\]"):
        neurohex.make("AmosFlat-v0", max_episode_steps=5000)
    with pytest.raises(ValueError, match="reward"):
        neurohex.make("AmosFlat-v0", reward="speed")
    with pytest.raises(ValueError, match="unknown"):
        neurohex.make("AmosGap-v0", gap_widht_m=0.1)
    env = neurohex.make("AmosGap-v0")
    env.reset()
    with pytest.raises(ValueError, match=r"shape \(19,\)"):
        env.step(np.zeros(5))
    with pytest.raises(ValueError, match="dtype"):
        env.step(np.array([True] * 19))
    a = env.stand_action()
    a[18] = np.inf
    with pytest.raises(ValueError, match="BJ.*not finite"):
        env.step(a)
    a[18] = 0.0
    a[4] = np.nan
    with pytest.raises(ValueError, match=r"action\[4\].*not finite"):
        env.step(a)
    with pytest.raises(ValueError, match="dtype"):
        env.step(np.array(["0.1"] * 19))


def test_version():
    assert neurohex.__version__ == "0.1.0"
    assert neurohex.MUJOCO_VERSION.startswith("2.")


def test_no_silent_warnings_in_a_plain_loop():
    env = neurohex.make("AmosObstacle-v0", controller="cpg")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env.reset(seed=1)
        for _ in range(5):
            env.step()
