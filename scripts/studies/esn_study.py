"""Shared helpers of the forward-model studies in scripts/studies/ (real or simulated series).

Every study trains a fresh echo state network online on the first 80 % of a series, one step
at a time (as `neurohex fm eval` does), freezes it and scores the held-out 20 % by NRMSE.
Optionally, intrinsic plasticity (IP) first runs alone over the training input for a number of
passes (`ip_passes`, an unsupervised pre-adaptation), after which the ordinary training runs.
"""
import csv
import json
import os
import sys

import numpy as np

import neurohex as nh

DEFAULT_DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data",
                            "amos2-tetrapod-ctr-footcontact")
TRAIN_FRACTION = 0.8  # the evaluation protocol of `neurohex fm eval`


def data_dir(arg):
    """The real recordings' folder: --data, else NEUROHEX_DATA_DIR, else the repository's data/..."""
    d = arg or os.environ.get("NEUROHEX_DATA_DIR") or DEFAULT_DATA
    d = os.path.abspath(d)
    if os.path.isdir(os.path.join(d, "amos2-tetrapod-ctr-footcontact")):
        d = os.path.join(d, "amos2-tetrapod-ctr-footcontact")
    if not os.path.exists(os.path.join(d, "InputData_4000.txt")):
        sys.exit(f"data folder {d}: InputData_4000.txt not found (give --data DIR)")
    return d


def real_series(folder, name="4000"):
    """(input, target) of the real recordings, e.g. name 4000 or 4900."""
    return (nh.read_series(os.path.join(folder, f"InputData_{name}.txt")),
            nh.read_series(os.path.join(folder, f"TargetData_{name}.txt")))


def sim_series(path):
    """(input, target) of R1 from a `neurohex run` series.csv (input.R1, foot.R1)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return (np.array([float(r["input.R1"]) for r in rows]),
            np.array([float(r["foot.R1"]) for r in rows]))


def model_weights(esn):
    """W, W_in, gain a, bias b of a model, from its model file text."""
    w = json.loads(esn.to_json())["weights"]
    return (np.array(w["weights"]), np.array(w["input_weights"]), np.array(w["gain"]),
            np.array(w["bias"]))


def effective_radius(esn, u, states):
    """Spectral radius of the mean linearisation diag(mean a·(1 − y²))·W over a run.

    u: the run's inputs (one per step), states: the states after each step. This is the radius
    that decides whether the network forgets its past (< 1) or makes its own activity (> 1).
    """
    w, w_in, a, b = model_weights(esn)
    bias = esn.params["state_bias"]
    prev = np.vstack([np.zeros((1, states.shape[1])), states[:-1]])
    z = prev @ w.T + np.outer(u, w_in[:, 0]) + bias
    y = np.tanh(a * z + b)
    slope = (a * (1.0 - y * y)).mean(axis=0)
    return float(max(abs(np.linalg.eigvals(np.diag(slope) @ w)))), float(y.std(axis=0).mean())


def evaluate(u, d, seed, ip_passes=0, with_diagnostics=False, **params):
    """Held-out NRMSE of a fresh network (and, with_diagnostics, a dict of diagnostics)."""
    n = nh.train_length(len(u), TRAIN_FRACTION)
    if ip_passes > 0:  # IP runs exactly the passes, then stays frozen while the readout trains
        params = {**params, "ip_schedule": "warmup", "ip_warmup_steps": ip_passes * n}
    esn = nh.Reservoir(seed=seed, **params)
    for _ in range(ip_passes):
        esn.run(u[:n])
        esn.reset_state()
    esn.fit(u[:n], d[:n])
    esn.learning = False
    pred, states = esn.run(u[n:], return_states=True)
    score = nh.nrmse(pred, d[n:])
    if not with_diagnostics:
        return score
    radius, out_std = effective_radius(esn, u[n:], states)
    _, _, a, b = model_weights(esn)
    return score, {"effective_radius": radius, "output_std": out_std,
                   "mean_gain": float(a.mean()), "mean_bias": float(b.mean())}


def parse_sets(items):
    """["leak=0.3", "ip_rule=gaussian"] → {"leak": 0.3, "ip_rule": "gaussian"}."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            sys.exit(f"--set {item}: expected KEY=VALUE")
        try:
            out[key] = float(value) if key != "size" else int(value)
        except ValueError:
            out[key] = value
    return out


def quartiles(values):
    v = np.asarray(values, dtype=float)
    return float(np.median(v)), float(np.percentile(v, 25)), float(np.percentile(v, 75))
