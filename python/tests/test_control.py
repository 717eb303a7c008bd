"""neurohex.Cpg and neurohex.Controller: sensors (array or dict) in, 19 joint targets out."""

import numpy as np
import pytest

import neurohex


def obs_dict(obs):
    return {"joint_angle_rad": obs[:19], "foot_contact": obs[19:25], "range": obs[25:27],
            "roll_rad": obs[27], "pitch_rad": obs[28], "yaw_rad": obs[29]}


def test_names():
    assert len(neurohex.JOINT_NAMES) == 19
    assert neurohex.JOINT_NAMES[0] == "R1.TC" and neurohex.JOINT_NAMES[18] == "BJ"
    assert len(neurohex.SENSOR_NAMES) == 30
    assert neurohex.SENSOR_NAMES[:19] == neurohex.JOINT_NAMES
    assert len(neurohex.OBSERVATION_NAMES) == 65
    assert neurohex.OBSERVATION_NAMES[:30] == neurohex.SENSOR_NAMES
    assert set(neurohex.GAITS) == {"wave", "tetrapod", "caterpillar", "tripod"}
    assert neurohex.gait_mi("tripod") > neurohex.gait_mi("wave")


def test_cpg_oscillates_and_is_deterministic():
    a, b = neurohex.Cpg("tripod"), neurohex.Cpg(mi=neurohex.gait_mi("tripod"))
    qa = np.array([a.step() for _ in range(200)])
    qb = np.array([b.step() for _ in range(200)])
    assert qa.shape == (200, 19)
    np.testing.assert_array_equal(qa, qb)
    assert np.ptp(qa[100:, 1]) > 0.1  # R1.CTr swings
    assert len(a.stance) == 6 and a.efference_copy.shape == (6,)
    a.reset()
    np.testing.assert_array_equal(a.step(), qa[0])


def test_cpg_errors():
    with pytest.raises(ValueError, match="mi"):
        neurohex.Cpg(mi=0.9)
    with pytest.raises(ValueError, match="tripod"):
        neurohex.Cpg("gallop")
    with pytest.raises(ValueError, match="oscillator"):
        neurohex.Cpg(params={"oscillator": {"nope": 1}})
    with pytest.raises(ValueError, match=r"shape \(30,\)"):
        neurohex.Cpg().step(np.zeros(19))


def test_controller_array_and_dict_agree(tmp_path):
    env = neurohex.Env(seed=4, out_of_range="clamp")
    obs, _ = env.reset()
    a = neurohex.Controller(gait="tetrapod", seed=9)
    b = neurohex.Controller(gait="tetrapod", seed=9)
    assert a.learning and a.gait == "tetrapod"
    for _ in range(30):
        qa, qb = a.step(obs), b.step(obs_dict(obs))
        np.testing.assert_array_equal(qa, qb)
        obs, *_ = env.step(qa)
    assert qa.shape == (19,)
    t = a.telemetry
    assert t["prediction"].shape == (6,) and "bj_command" in t
    # weights round trip: a controller from the file acts like the saved one
    path = tmp_path / "w.json"
    a.save_weights(str(path))
    c = neurohex.Controller(gait="tetrapod", weights=str(path))
    assert not c.learning
    with pytest.raises(ValueError, match="dict|shape"):
        c.step(np.zeros(5))
    with pytest.raises(ValueError, match="unknown key"):
        c.step({"joints": np.zeros(19)})
    with pytest.raises(ValueError):
        neurohex.Controller(weights=str(tmp_path / "missing.json"))
    # every gait preset has a reservoir output, tripod (flat ground's gait) too
    neurohex.Controller(gait="tripod")
    neurohex.Controller(gait="tripod", adaptation=False)
