"""neurohex.Reservoir: numpy in/out, parameters, errors, files, and the CLI's numbers."""

import json
import subprocess

import numpy as np
import pytest

import neurohex


def test_reproduces_fm_eval_exactly(cli, fm_data, tmp_path):
    """Same seed, same data, same protocol: the CLI's NRMSEs, bit for bit, defaults and a
    config that changes parameters of every section."""
    config = tmp_path / "fm.yaml"
    config.write_text("reservoir: {size: 40, spectral_radius: 0.9, leak: 0.7, "
                      "leak_convention: reference_code}\n"
                      "ip: {rule: weibull, eta: 0.001, warmup_steps: 500}\n"
                      "rls: {forgetting: 0.995}\nreadout: {mode: paper_sum}\n")
    kwargs_of = {
        None: {},
        config: dict(size=40, spectral_radius=0.9, leak=0.7, leak_convention="reference_code",
                     ip_rule="weibull", ip_eta=0.001, ip_warmup_steps=500,
                     rls_forgetting=0.995, readout_mode="paper_sum"),
    }
    inp, tgt = fm_data / "InputData_4000_noise.txt", fm_data / "TargetData_4000.txt"
    u, d = neurohex.read_series(str(inp)), neurohex.read_series(str(tgt))
    n_train = neurohex.train_length(len(u), 0.8)
    for cfg, kwargs in kwargs_of.items():
        cmd = [cli, "fm", "eval", "--input", str(inp), "--target", str(tgt), "--seed", "7",
               "--seeds", "3", "--json"]
        if cfg:
            cmd += ["--config", str(cfg)]
        out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        mine = []
        for seed in (7, 8, 9):
            r = neurohex.Reservoir(seed=seed, **kwargs)
            r.fit(u[:n_train], d[:n_train])
            r.learning = False
            mine.append(neurohex.nrmse(r.run(u[n_train:]), d[n_train:]))
        assert mine == out["nrmse"], (cfg, mine, out["nrmse"])


def test_step_train_equal_fit_and_run(fm_data):
    u = neurohex.read_series(str(fm_data / "InputData_4900.txt"))[:600]
    d = neurohex.read_series(str(fm_data / "TargetData_4900.txt"))[:600]
    a, b = neurohex.Reservoir(seed=3), neurohex.Reservoir(seed=3)
    online = np.array([a.train(float(x), float(y)) for x, y in zip(u[:500], d[:500])])
    batch = b.fit(u[:500].reshape(-1, 1), d[:500].reshape(-1, 1))
    np.testing.assert_array_equal(online, batch)
    np.testing.assert_array_equal(a.readout_weights, b.readout_weights)
    a.learning = b.learning = False
    stepped = np.array([a.step(x) for x in u[500:]])
    preds, states = b.run(u[500:], return_states=True)
    np.testing.assert_array_equal(stepped, preds)
    assert states.shape == (100, 30)
    np.testing.assert_array_equal(states[-1], b.state)
    # the trained model predicts: better than a constant
    assert neurohex.nrmse(preds, d[500:]) < 0.5


def test_parameters_map_and_validate():
    r = neurohex.Reservoir(inputs=2, outputs=3, seed=5, size=12, leak=0.5, ip_rule="gaussian",
                           rls_beta=1e-3, readout_mode="paper_sum")
    p = r.params
    assert (p["size"], p["leak"], p["ip_rule"], p["rls_beta"], p["readout_mode"]) == (
        12, 0.5, "gaussian", 1e-3, "paper_sum")
    assert (r.inputs, r.outputs, r.size, r.seed) == (2, 3, 12, 5)
    assert r.input_weights.shape == (12, 2) and r.weights.shape == (12, 12)
    assert r.readout_weights.shape == (3, 12)
    # every reported key is accepted back
    again = neurohex.Reservoir(inputs=2, outputs=3, seed=5, **p)
    assert again.params == p
    np.testing.assert_array_equal(again.weights, r.weights)
    # the true spectral radius is the one asked for
    assert abs(max(abs(np.linalg.eigvals(r.weights))) - 0.95) < 1e-9


@pytest.mark.parametrize("kwargs, words", [
    (dict(leak=2.0), ["leak", "(0, 1]"]),
    (dict(size=0), ["size"]),
    (dict(size=2.5), ["size"]),
    (dict(ip_rule="weird"), ["rule", "weird", "weibull"]),
    (dict(spectral_radius="big"), ["spectral_radius"]),
    (dict(bogus=1), ["bogus", "ip_rule", "rls_forgetting"]),
    (dict(rls_forgetting=1.5), ["forgetting"]),
])
def test_bad_parameters_raise_value_error(kwargs, words):
    with pytest.raises(ValueError) as e:
        neurohex.Reservoir(**kwargs)
    for w in words:
        assert w in str(e.value)


def test_bad_arrays_name_the_expected_shape():
    r = neurohex.Reservoir(inputs=2)
    with pytest.raises(ValueError, match=r"shape \(T, 2\)"):
        r.run(np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"shape \(T, 2\)"):
        r.run(np.zeros(5))
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        r.step(np.zeros(3))
    with pytest.raises(ValueError, match="dtype"):
        r.run(np.array([["a", "b"]]))
    with pytest.raises(ValueError, match="equally long"):
        r.fit(np.zeros((5, 2)), np.zeros(4))
    with pytest.raises(ValueError, match="active"):
        r.predict(1)
    r.learning = False
    with pytest.raises(ValueError, match="learning is off"):
        r.fit(np.zeros((5, 2)), np.zeros(5))
    # integer arrays and lists are real numbers: accepted
    r1 = neurohex.Reservoir()
    assert r1.run([0, 1, 2]).shape == (3,)


def test_save_load_continues_exactly(tmp_path, fm_data):
    u = neurohex.read_series(str(fm_data / "InputData_4000.txt"))[:400]
    d = neurohex.read_series(str(fm_data / "TargetData_4000.txt"))[:400]
    r = neurohex.Reservoir(seed=2, ip_rule="weibull")
    r.fit(u[:300], d[:300])
    path = tmp_path / "m.json"
    r.save(str(path))
    loaded = neurohex.Reservoir.load(str(path))
    assert loaded.params == r.params and loaded.learning_steps == r.learning_steps
    np.testing.assert_array_equal(loaded.fit(u[300:], d[300:]), r.fit(u[300:], d[300:]))
    again = neurohex.Reservoir.from_json(r.to_json())
    np.testing.assert_array_equal(again.state, r.state)
    path.write_text(path.read_text()[:200])
    with pytest.raises(ValueError, match="m.json"):
        neurohex.Reservoir.load(str(path))
    with pytest.raises(ValueError):
        neurohex.Reservoir.load(str(tmp_path / "missing.json"))


def test_nrmse_matches_numpy():
    rng = np.random.default_rng(0)
    t, p = rng.normal(size=100), rng.normal(size=100)
    assert neurohex.nrmse(p, t) == pytest.approx(np.sqrt(np.mean((p - t) ** 2)) / np.std(t),
                                                  rel=1e-12)


# pickle stores the complete state (the median3 filter's last samples too); the model file
# (save/to_json) does not store the filter's samples, so a loaded model restarts the filter.
@pytest.mark.parametrize("input_filter", ["none", "median3"])
def test_pickle_round_trip_continues_exactly(input_filter):
    import copy
    import pickle

    r = neurohex.Reservoir(seed=4, size=10, input_filter=input_filter)
    r.fit(np.sin(np.arange(50) / 5.0), np.cos(np.arange(50) / 5.0))
    copies = [pickle.loads(pickle.dumps(r)), copy.deepcopy(r)]
    x = np.linspace(-1.0, 1.0, 20)
    expected = r.run(x)
    for other in copies:
        assert other.params == r.params and other.seed == 4 and other.learning
        np.testing.assert_array_equal(other.readout_weights, r.readout_weights)
        np.testing.assert_array_equal(other.run(x), expected)
