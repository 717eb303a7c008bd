"""Save and restore: Env.get_state()/set_state(), copy.deepcopy and pickle of Env and
Controller; the next steps after a restore are bit-identical to those after the save."""

import copy
import pickle

import numpy as np
import pytest

import neurohex

AFTER = 500  # steps compared after the save


def run(env, steps, actions=None):
    """(observations, rewards, last actions, info) of `steps` steps."""
    obs, rewards, acts, info = [], [], [], None
    for t in range(steps):
        o, r, terminated, truncated, info = env.step(None if actions is None else actions[t])
        obs.append(o)
        rewards.append(r)
        acts.append(env.last_action)
        assert not (terminated or truncated), f"the episode ended at step {t}"
    return np.array(obs), np.array(rewards), np.array(acts), info


def assert_same(a, b):
    np.testing.assert_array_equal(a[0], b[0])  # observations
    np.testing.assert_array_equal(a[1], b[1])  # rewards
    np.testing.assert_array_equal(a[2], b[2])  # joint targets
    assert a[3] == b[3]  # info


def test_restore_and_deepcopy_mid_gap_crossing_continue_bit_for_bit():
    # a learning controller (RLS readouts, reservoir states, CPG, reflexes) crossing the gap
    env = neurohex.make("AmosGap-v0", controller="adaptive", seed=1)
    env.reset(seed=1)
    front = env.body_names.index("front")
    steps = 0
    while env.body_pos[front, 0] < 0.0:  # until the front segment is over the gap (x >= 0)
        env.step()
        steps += 1
        assert steps < 2000
    state = env.get_state()
    twin = copy.deepcopy(env)
    assert twin.controller is not env.controller
    reference = run(env, AFTER)
    assert reference[3]["distance_m"] > 0.05  # it walked on
    env.set_state(state)
    assert_same(run(env, AFTER), reference)
    assert_same(run(twin, AFTER), reference)
    # the state is reusable (set_state copies from it)
    env.set_state(state)
    again = run(env, 50)
    for k in range(3):
        np.testing.assert_array_equal(again[k], reference[k][:50])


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
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(with_ctl)


def test_controller_deepcopy_and_pickle(tmp_path):
    env = neurohex.Env(scenario="flat", seed=2, gait="tetrapod", out_of_range="clamp")
    obs, _ = env.reset()
    ctl = neurohex.Controller(gait="tetrapod", seed=5)  # fresh, learning
    for _ in range(80):
        obs, *_ = env.step(ctl.step(obs))
    twin = copy.deepcopy(ctl)
    obs_list = []
    for _ in range(40):
        obs_list.append(obs)
        obs, *_ = env.step(ctl.step(obs))
    # the copy continues exactly (the original has moved on: replay its inputs)
    fresh = copy.deepcopy(twin)
    a = [twin.step(o) for o in obs_list]
    b = [fresh.step(o) for o in obs_list]
    np.testing.assert_array_equal(a, b)
    # pickle keeps the parameters, gait, learning flag and every forward-model weight: the
    # unpickled controller equals one loaded from save_weights
    clone = pickle.loads(pickle.dumps(ctl))
    path = tmp_path / "w.json"
    ctl.save_weights(str(path))
    loaded = neurohex.Controller(gait="tetrapod", weights=str(path), params=ctl.params,
                                 learning=ctl.learning)
    assert clone.gait == "tetrapod" and clone.learning == ctl.learning
    assert clone.params == ctl.params
    np.testing.assert_array_equal([clone.step(o) for o in obs_list],
                                  [loaded.step(o) for o in obs_list])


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
