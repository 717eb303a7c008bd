"""A Python Env run is the CLI's run: same weights and seed give the same joint targets and
forward-model predictions at every step and the same summary (summary.json's outcome fields in
info), after any number of Controller/Env resets."""

import csv
import json
import subprocess

import numpy as np

import neurohex

STEPS = 420  # past the error integrators' warm-up (300 steps): the reflexes can act


def cli_series(cli, tmp_path, weights, seed):
    out = tmp_path / f"run{seed}"
    subprocess.run([cli, "run", "--scenario", "gap", "--gait", "caterpillar", "--weights",
                    str(weights), "--seed", str(seed), "--steps", str(STEPS), "--out", str(out)],
                   check=False, capture_output=True)
    with open(out / "series.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    with open(out / "summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    targets = np.array([[float(r[f"target.{j}"]) for j in neurohex.JOINT_NAMES] for r in rows])
    pred = np.array([float(r["pred.R1"]) for r in rows])
    return targets, pred, summary


def python_series(env, seed):
    env.reset(seed=seed)
    targets, pred, info = [], [], None
    for _ in range(STEPS):
        info = env.step()[4]
        targets.append(env.last_action)
        pred.append(env.controller.telemetry["pred"][0])
    return np.array(targets), np.array(pred), info


def test_env_run_equals_cli_run_after_resets(cli, tmp_path):
    weights = tmp_path / "w.json"
    subprocess.run([cli, "train", "--out", str(weights), "--steps-per-gait", "300",
                    "--eval-steps", "50", "--transition-steps", "20"], check=True,
                   capture_output=True)
    ctl = neurohex.Controller(gait="caterpillar", weights=str(weights))
    env = neurohex.Env(scenario="gap", gait="caterpillar", seed=3, controller=ctl)
    env.reset()
    for _ in range(50):  # a partial episode first: the resets must undo it
        env.step()
    ctl.reset()
    for seed in (3, 4, 3):
        expected_targets, expected_pred, summary = cli_series(cli, tmp_path, weights, seed)
        targets, pred, info = python_series(env, seed)
        # series.csv rounds targets to 6 decimals and predictions to 5 significant digits.
        np.testing.assert_allclose(targets, expected_targets, atol=6e-7, rtol=0)
        np.testing.assert_allclose(pred, expected_pred, rtol=1e-4, atol=1e-5)
        # the summary: every outcome field summary.json and info share (one list)
        for key in neurohex.SUMMARY_FIELDS:
            assert info[key] == summary[key], key
