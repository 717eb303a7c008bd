"""neurohex.Env: Gymnasium-style loop over the simulated robot."""

import numpy as np
import pytest

import neurohex

# summary.json's outcome fields (one list, neurohex.SUMMARY_FIELDS), what an Env adds, and the
# older names time_s (= sim_time_s) and reached_at_s (= success_time_s)
INFO_KEYS = {"distance_m", "lateral_drift_m", "heading_change_deg", "max_roll_deg",
             "max_pitch_deg", "energy_j", "cost_of_transport", "success", "success_time_s",
             "flipped", "sim_time_s", "steps", "unstable", "failure", "time_s", "reached_at_s"}


def test_reset_is_seeded():
    env = neurohex.Env(scenario="uneven", seed=3)
    a, _ = env.reset()
    assert a.shape == (65,) and a.dtype == np.float64
    b, _ = env.reset()  # seed 4
    assert env.seed == 4
    c, _ = env.reset(seed=3)
    np.testing.assert_array_equal(a, c)
    assert not np.array_equal(a, b)
    assert env.gait == "tetrapod" and env.scenario == "uneven"


def test_python_acts_reward_is_progress():
    env = neurohex.Env(seed=1, out_of_range="clamp")  # the CPG may command past a joint range
    env.reset()
    cpg = neurohex.Cpg("tripod")
    total = 0.0
    obs = None
    for _ in range(120):
        q = cpg.step(None if obs is None else obs[:30])
        obs, reward, terminated, truncated, info = env.step(q)
        total += reward
        assert not terminated and not truncated
    assert set(info) == INFO_KEYS | {"progress_m"}
    assert info["steps"] == 120 and info["success"] is None
    assert total == pytest.approx(info["distance_m"], abs=1e-12)
    assert info["distance_m"] > 0.05  # the tripod gait walks forward
    np.testing.assert_array_equal(env.last_action, np.clip(q, env.action_space.low,
                                                           env.action_space.high))


def test_builtin_controller_and_truncation():
    env = neurohex.Env(seed=2, controller="cpg", gait="tripod")
    env.reset()
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step()
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated
    assert steps == round(env.time_limit_s / env.dt)
    assert info["distance_m"] > 0.5
    with pytest.raises(RuntimeError, match="reset"):
        env.step()
    # a second episode starts again from the stand
    env.reset()
    assert env.info["steps"] == 0


def test_success_terminates():
    env = neurohex.Env(scenario="gap", gait="tripod", controller="cpg", seed=5, gap_width_m=0.0)
    env.reset()
    for _ in range(1500):
        obs, reward, terminated, truncated, info = env.step()
        if terminated or truncated:
            break
    assert terminated and info["success"] is True and not info["flipped"]
    assert info["reached_at_s"] == pytest.approx(info["time_s"])


def test_instability_terminates():
    env = neurohex.Env(seed=1, controller="cpg", world={"stability": {"max_root_speed_m_s": 0.01}})
    env.reset()
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step()
        if terminated:
            break
    assert terminated and info["unstable"] and "limit 0.01" in info["failure"]


def test_controller_object_is_used():
    c = neurohex.Controller(gait="tetrapod", seed=1)
    env = neurohex.Env(seed=1, controller=c)
    assert env.controller is c
    env.reset()
    for _ in range(20):
        env.step()
    assert np.any(c.telemetry["prediction"] != 0.0)


def test_bad_input():
    with pytest.raises(ValueError, match="flat"):
        neurohex.Env(scenario="moon")
    with pytest.raises(ValueError, match="gap_width_m"):
        neurohex.Env(scenario="gap", gap_width_m=5.0)
    with pytest.raises(ValueError, match="unknown"):
        neurohex.Env(gap_widht_m=0.1)
    with pytest.raises(ValueError, match="controller"):
        neurohex.Env(controller="magic")
    env = neurohex.Env()
    with pytest.raises(RuntimeError, match="reset"):
        env.step(env.stand_action())
    env.reset()
    with pytest.raises(ValueError, match=r"shape \(19,\)"):
        env.step(np.zeros(18))
    with pytest.raises(ValueError, match=r"shape \(19,\)"):
        env.step(np.zeros((19, 1)))
    with pytest.raises(ValueError, match="dtype"):
        env.step(np.array(["x"] * 19))
    bad = env.stand_action()
    bad[4] = np.nan
    with pytest.raises(ValueError, match="R2.CTr"):
        env.step(bad)
    with pytest.raises(ValueError, match="no action"):
        env.step()
    # float32 and lists are fine
    env.step(env.stand_action().astype(np.float32))
    env.step(list(env.stand_action()))


def test_render():
    env = neurohex.Env(scenario="obstacle", render_width=64, render_height=48,
                       render_mode="rgb_array")
    env.reset()
    try:
        img = env.render()
    except neurohex.RenderError as e:
        pytest.skip(f"no EGL here: {e}")
    assert img.shape == (48, 64, 3) and img.dtype == np.uint8
    assert img.std() > 1.0  # not a blank picture
    env.step(env.stand_action())
    assert env.render().shape == (48, 64, 3)


def test_observe_mode_equals_python_loop():
    """Env(controller="cpg").step() is the same as Python feeding a pure-CPG Controller."""
    a = neurohex.Env(scenario="obstacle", seed=6, controller="cpg")
    b = neurohex.Env(scenario="obstacle", seed=6, out_of_range="clamp")
    ctl = neurohex.Controller(gait=b.gait, seed=6, adaptation=False)
    (obs_a, _), (obs_b, _) = a.reset(), b.reset()
    np.testing.assert_array_equal(obs_a, obs_b)
    for _ in range(60):
        obs_a, ra, *_ = a.step()
        obs_b, rb, *_ = b.step(ctl.step(obs_b))
        np.testing.assert_array_equal(obs_a, obs_b)
        assert ra == rb
    np.testing.assert_array_equal(a.last_action, b.last_action)  # the world clamps the same
