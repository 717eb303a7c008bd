"""The examples run: the forward-model notebook script, and the Optuna study with SQLite
storage shared by two worker processes."""

import os
import subprocess
import sys

import pytest

import neurohex

optuna = pytest.importorskip("optuna")


def run(args, **kw):
    env = dict(os.environ)
    return subprocess.run([sys.executable, *map(str, args)], env=env, capture_output=True,
                          text=True, timeout=120, **kw)


def test_train_forward_model_plots(source_dir, fm_data, tmp_path):
    out, model = tmp_path / "fm.png", tmp_path / "fm.json"
    r = run([source_dir / "examples" / "train_forward_model.py", "--data", fm_data, "--out", out,
             "--save-model", model, "--seed", "2"])
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 10_000 and out.read_bytes()[:4] == b"\x89PNG"
    assert "held-out NRMSE" in r.stdout
    assert neurohex.Reservoir.load(str(model)).seed == 2


def test_optuna_sqlite_two_workers(source_dir, fm_data, tmp_path):
    script = source_dir / "examples" / "optuna_study.py"
    storage = f"sqlite:///{tmp_path / 'study.db'}"
    common = ["--storage", storage, "--study", "t"]
    r = run([script, "create", *common])
    assert r.returncode == 0, r.stderr
    workers = [
        subprocess.Popen([sys.executable, str(script), "work", *common, "--trials", "3",
                          "--seeds", "1", "--length", "1500", "--data", str(fm_data),
                          "--sampler-seed", str(i)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
        for i in (1, 2)
    ]
    for w in workers:
        _, err = w.communicate(timeout=120)
        assert w.returncode == 0, err
    study = optuna.load_study(study_name="t", storage=storage)
    complete = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    assert len(study.trials) == 6 and len(complete) >= 5
    assert {"spectral_radius", "leak", "ip_rule"} <= set(study.best_params)
    assert 0.0 < study.best_value < 5.0
    r = run([script, "best", *common])
    assert r.returncode == 0 and "best median NRMSE" in r.stdout
