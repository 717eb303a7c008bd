"""Save and restore: Env.get_state()/set_state(), copy.deepcopy and pickle of Env and
Controller; the next steps after a restore are bit-identical to those after the save."""

import copy
import pickle

import numpy as np
import pytest

import neurohex

AFTER = 500  # steps compared after the save


def run(env, steps, actions=None):
    """(observations, rewards, last actions, info, how it ended) of up to `steps` steps: the
    episode may end first (the robot is across), and a restored copy must end at the same step."""
    obs, rewards, acts, info, ended = [], [], [], None, None
    for t in range(steps):
        o, r, terminated, truncated, info = env.step(None if actions is None else actions[t])
        obs.append(o)
        rewards.append(r)
        acts.append(env.last_action)
        if terminated or truncated:
            ended = (t, terminated, truncated)
            break
    return np.array(obs), np.array(rewards), np.array(acts), info, ended


def assert_same(a, b):
    np.testing.assert_array_equal(a[0], b[0])  # observations
    np.testing.assert_array_equal(a[1], b[1])  # rewards
    np.testing.assert_array_equal(a[2], b[2])  # joint targets
    assert a[3] == b[3]  # info
    assert a[4] == b[4]  # the step and the way the episode ended, if it did


def walk_onto_the_gap(env):
    """Steps the built-in controller until the front segment is over the gap (x >= 0)."""
    front = env.body_names.index("front")
    steps = 0
    while env.body_pos[front, 0] < 0.0:
        env.step()
        steps += 1
        assert steps < 2000
    return steps


def test_restore_and_deepcopy_mid_gap_crossing_continue_bit_for_bit():
    # a learning controller (RLS readouts, reservoir states, CPG, reflexes) crossing the gap
    env = neurohex.make("AmosGap-v0", controller="adaptive", seed=1)
    env.reset(seed=1)
    walk_onto_the_gap(env)
    state = env.get_state()
    twin = copy.deepcopy(env)
    assert twin.controller is not env.controller
    reference = run(env, AFTER)
    assert reference[3]["distance_m"] > 0.05  # it walked on
    assert len(reference[0]) > 200  # most of the crossing is compared, even if it ends
    env.set_state(state)
    assert_same(run(env, AFTER), reference)
    assert_same(run(twin, AFTER), reference)
    # the state is reusable (set_state copies from it)
    env.set_state(state)
    again = run(env, 50)
    for k in range(3):
        np.testing.assert_array_equal(again[k], reference[k][:50])


@pytest.mark.parametrize("controller", ["adaptive", "cpg", "object"])
def test_pickle_env_with_its_controller_mid_gap_crossing_continues_bit_for_bit(controller):
    # the unpickled Env resumes where it was (controller included), not as after reset()
    ctl = (neurohex.Controller(gait="caterpillar", seed=7) if controller == "object"
           else controller)
    env = neurohex.make("AmosGap-v0", controller=ctl, seed=1)
    env.reset(seed=1)
    walk_onto_the_gap(env)
    blob = pickle.dumps(env)
    copies = [pickle.loads(blob), copy.deepcopy(env)]
    reference = run(env, AFTER)
    assert reference[3]["distance_m"] > 0.05
    assert len(reference[0]) > 200
    for other in copies:
        assert other.seed == 1 and other.info["steps"] == env.info["steps"] - len(reference[0])
        if controller == "object":
            assert other.controller is not env.controller
        assert_same(run(other, AFTER), reference)
    # the unpickled Env's controller telemetry is where the original's is
    if controller != "cpg":
        for key, value in env.controller.telemetry.items():
            np.testing.assert_array_equal(copies[0].controller.telemetry[key], value)


def test_pickle_env_continues_bit_for_bit():
    env = neurohex.make("AmosUneven-v0", seed=4, out_of_range="clamp")
    cpg = neurohex.Cpg("tetrapod")
    actions = np.array([cpg.step() for _ in range(200 + 300)])
    env.reset(seed=4)
    run(env, 200, actions[:200])
    blob = pickle.dumps(env)
    copies = [pickle.loads(blob), copy.deepcopy(env)]
    reference = run(env, 300, actions[200:])
    for other in copies:
        assert other.spec.id == "AmosUneven-v0" and other.seed == 4
        assert_same(run(other, 300, actions[200:]), reference)


def test_state_of_another_scene_or_version_is_refused():
    gap = neurohex.make("AmosGap-v0", seed=1)
    gap.reset()
    wide = neurohex.make("AmosGap-v0", seed=1, gap_width_m=0.2)
    wide.reset()
    with pytest.raises(ValueError, match="another scene"):
        wide.set_state(gap.get_state())
    flat = neurohex.make("AmosFlat-v0")
    flat.reset()
    with pytest.raises(ValueError, match="another scene"):
        flat.set_state(gap.get_state())
    old = gap.get_state()
    old.version = "0.0.1"
    with pytest.raises(ValueError, match="0.0.1"):
        gap.set_state(old)
    with pytest.raises(TypeError, match="EnvState"):
        gap.set_state({"qpos": gap.qpos})
    with_ctl = neurohex.make("AmosGap-v0", seed=1, controller="cpg")
    with_ctl.reset()
    with pytest.raises(ValueError, match="controller"):
        gap.set_state(with_ctl.get_state())
    adaptive = neurohex.make("AmosGap-v0", seed=1, controller="adaptive")
    adaptive.reset()
    blob = with_ctl._core._state_to_bytes(with_ctl.get_state()._core)
    with pytest.raises(ValueError, match="another built-in controller"):
        adaptive._core._state_from_bytes(blob)
    with pytest.raises(ValueError, match="truncated"):
        with_ctl._core._state_from_bytes(blob[:-3])
    with pytest.raises(ValueError, match="trailing data"):
        with_ctl._core._state_from_bytes(blob + b"x")
    with pytest.raises(ValueError, match="not a Env state"):
        with_ctl._core._state_from_bytes(b"NHCTLSTA" + blob[8:])
    with pytest.raises(ValueError, match="format version"):
        with_ctl._core._state_from_bytes(blob[:8] + b"\x63\0\0\0" + blob[12:])
    with pytest.raises(ValueError, match="another memory layout"):
        with_ctl._core._state_from_bytes(blob[:12] + bytes(8) + blob[20:])


def test_controller_pickle_and_deepcopy_resume_exactly():
    env = neurohex.Env(scenario="gap", seed=2, gait="caterpillar", out_of_range="clamp")
    obs, _ = env.reset()
    ctl = neurohex.Controller(gait="caterpillar", seed=5)  # fresh, learning
    for _ in range(150):
        obs, *_ = env.step(ctl.step(obs))
    copies = [pickle.loads(pickle.dumps(ctl)), copy.deepcopy(ctl), copy.copy(ctl)]
    # the original and every copy see the same observations: the Env follows the original
    expected, seen = [], []
    for _ in range(AFTER):
        seen.append(obs)
        action = ctl.step(obs)
        expected.append(action)
        obs, _, terminated, truncated, _ = env.step(action)
        assert not (terminated or truncated)
    for other in copies:
        assert other is not ctl and other.gait == "caterpillar" and other.learning
        assert other.params == ctl.params
        np.testing.assert_array_equal([other.step(o) for o in seen], expected)
        for key, value in ctl.telemetry.items():
            np.testing.assert_array_equal(other.telemetry[key], value)


def test_controller_with_trained_weights_pickles_exactly(tmp_path):
    fresh = neurohex.Controller(gait="tetrapod", seed=3)
    env = neurohex.Env(scenario="flat", seed=1, gait="tetrapod", out_of_range="clamp")
    obs, _ = env.reset()
    for _ in range(100):
        obs, *_ = env.step(fresh.step(obs))
    path = tmp_path / "w.json"
    fresh.save_weights(str(path))
    ctl = neurohex.Controller(gait="tetrapod", weights=str(path))  # learning off
    for _ in range(60):
        obs, *_ = env.step(ctl.step(obs))
    clone = pickle.loads(pickle.dumps(ctl))
    assert not clone.learning
    seen, expected = [], []
    for _ in range(100):
        seen.append(obs)
        expected.append(ctl.step(obs))
        obs, *_ = env.step(expected[-1])
    np.testing.assert_array_equal([clone.step(o) for o in seen], expected)
    # reset() of the unpickled controller goes back to the start states of the original
    ctl.reset()
    clone.reset()
    np.testing.assert_array_equal([clone.step(o) for o in seen], [ctl.step(o) for o in seen])


def unpickle_state(cls, blob):
    """What pickle.loads does with a pickled object's state."""
    obj = cls.__new__(cls)
    obj.__setstate__(blob)
    return obj


def test_controller_and_reservoir_unpickle_refuse_bad_bytes():
    blob = neurohex.Controller(gait="tetrapod", seed=1).__getstate__()
    assert isinstance(blob, bytes)
    with pytest.raises(ValueError, match="truncated"):
        unpickle_state(neurohex.Controller, blob[:-1])
    with pytest.raises(ValueError, match="trailing data"):
        unpickle_state(neurohex.Controller, blob + b"\0")
    with pytest.raises(ValueError, match="not a Controller state"):
        unpickle_state(neurohex.Controller, b"NHESNSTA" + blob[8:])
    with pytest.raises(ValueError, match="another memory layout"):
        unpickle_state(neurohex.Controller, blob[:12] + bytes(8) + blob[20:])
    r_blob = neurohex.Reservoir(seed=1, size=5).__getstate__()
    with pytest.raises(ValueError, match="not a Reservoir state"):
        unpickle_state(neurohex.Reservoir, blob)
    with pytest.raises(ValueError, match="format version"):
        unpickle_state(neurohex.Reservoir, r_blob[:8] + b"\x63\0\0\0" + r_blob[12:])


def test_reservoir_pickle_and_deepcopy_still_work():
    r = neurohex.Reservoir(seed=3, size=8, input_filter="none")
    r.fit(np.sin(np.arange(30) / 4.0), np.cos(np.arange(30) / 4.0))
    x = np.linspace(-1, 1, 10)
    expected = copy.deepcopy(r).run(x)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(r)).run(x), expected)


def test_write_mjcf(tmp_path):
    env = neurohex.make("AmosUneven-v0", seed=2)
    env.reset()
    written = env.write_mjcf(str(tmp_path / "scene.xml"))
    assert [p.split("/")[-1] for p in written] == ["scene.hfield.bin", "scene.xml"]
    text = (tmp_path / "scene.xml").read_text()
    assert 'file="scene.hfield.bin"' in text and '<key name="start"' in text


def _steps(env, n):
    return np.array([env.step()[0] for _ in range(n)])


@pytest.mark.parametrize("spec", [
    "payload:1.2@2", "foot-gain:L1:0.5@2", "leg-short:R2:0.6@2", "soft-ground:0.3@2",
    "slope:5@2", "leg-lifted:R2@2"])
def test_states_across_a_change_onset_continue_bit_for_bit(spec):
    # set_state back to before the onset puts the model back (pristine, then re-changed at
    # the onset); deepcopy and pickle after the onset carry the changed model
    env = neurohex.Env(scenario="flat", gait="tetrapod", seed=1, controller="cpg", changes=[spec])
    env.reset()
    _steps(env, 20)  # 0.74 s, before the onset
    before = env.get_state()
    expected = _steps(env, 200)  # through the onset at 2 s
    env.set_state(before)
    np.testing.assert_array_equal(_steps(env, 200), expected)
    copies = [copy.deepcopy(env), pickle.loads(pickle.dumps(env))]
    expected = _steps(env, 100)
    np.testing.assert_array_equal(_steps(copies[0], 100), expected)
    # pickle goes through the world-state bytes, whose mj_forward once re-normalised the root
    # quaternion in qpos (1 ulp; then 1e-13 in the joints after a payload's or lifted leg's onset)
    np.testing.assert_array_equal(_steps(copies[1], 100), expected)


def test_state_with_other_changes_is_refused():
    changed = neurohex.Env(changes=["payload:1.2@2"])
    changed.reset()
    plain = neurohex.Env()
    plain.reset()
    with pytest.raises(ValueError, match=r"changes \['payload:1.2@2'\], this Env has \[\]"):
        plain.set_state(changed.get_state())
