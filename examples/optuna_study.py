#!/usr/bin/python3
"""Tune the forward model's spectral radius, leak and intrinsic plasticity with Optuna.

One study lives in a database given as a URL, so any number of worker processes, on one machine
or many, share it:

    # one machine: SQLite. Create the study ONCE, then start the workers.
    ex=examples/optuna_study.py; export PYTHONPATH=build/python
    /usr/bin/python3 $ex create --storage sqlite:///fm.db --study fm
    for i in 1 2; do /usr/bin/python3 $ex work --storage sqlite:///fm.db --study fm \
        --trials 20 --sampler-seed $i & done; wait
    /usr/bin/python3 $ex best --storage sqlite:///fm.db --study fm

    # many machines: PostgreSQL (needs python3-psycopg2 on every worker), same commands with
    #   --storage postgresql://user:password@dbhost/neurohex
    # e.g. one Slurm array task per worker (docs/python.md).

Objective: the median held-out NRMSE of `neurohex fm eval` (train online on the first 80 %,
freeze, score the rest) over --seeds seeds on the real recordings; lower is better.
Creating the study first matters with SQLite: two workers that both create a new study race
and one crashes (measured on our Slurm test cluster).
"""

import argparse
import os
import pathlib
import sys

import numpy as np
import optuna

import neurohex

REPO = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_DATA = pathlib.Path(
    os.environ.get("NEUROHEX_DATA_DIR", REPO.parent / "shared" / "data")
) / "amos2-tetrapod-ctr-footcontact"


def suggest_params(trial):
    """The search space: spectral radius, leak, and the IP rule with its parameters."""
    p = {
        "spectral_radius": trial.suggest_float("spectral_radius", 0.5, 1.3),
        "leak": trial.suggest_float("leak", 0.1, 1.0),
        "ip_rule": trial.suggest_categorical("ip_rule", ["off", "weibull", "gaussian"]),
    }
    if p["ip_rule"] != "off":
        p["ip_eta"] = trial.suggest_float("ip_eta", 1e-5, 1e-2, log=True)
        p["ip_schedule"] = trial.suggest_categorical("ip_schedule", ["warmup", "always"])
    if p["ip_rule"] == "weibull":
        p["ip_weibull_shape"] = trial.suggest_float("ip_weibull_shape", 1.0, 4.0)
        p["ip_weibull_scale"] = trial.suggest_float("ip_weibull_scale", 0.1, 0.6)
    if p["ip_rule"] == "gaussian":
        p["ip_gaussian_std"] = trial.suggest_float("ip_gaussian_std", 0.05, 0.5)
    return p


def evaluate(params, u, d, seeds, train_fraction=0.8):
    """Median held-out NRMSE over seeds 1..seeds, by the `neurohex fm eval` protocol."""
    n_train = neurohex.train_length(len(u), train_fraction)
    scores = []
    for seed in range(1, seeds + 1):
        fm = neurohex.Reservoir(seed=seed, **params)
        fm.fit(u[:n_train], d[:n_train])
        fm.learning = False
        scores.append(neurohex.nrmse(fm.run(u[n_train:]), d[n_train:]))
    return float(np.median(scores))


def load_data(args):
    u = neurohex.read_series(str(args.data / f"InputData_{args.series}.txt"))
    d = neurohex.read_series(str(args.data / f"TargetData_{args.series.replace('_noise', '')}.txt"))
    if args.length:
        u, d = u[: args.length], d[: args.length]
    return u, d


def cmd_create(args):
    optuna.create_study(study_name=args.study, storage=args.storage, direction="minimize",
                        load_if_exists=True)
    print(f"study {args.study!r} ready in {args.storage}")


def cmd_work(args):
    u, d = load_data(args)
    study = optuna.load_study(study_name=args.study, storage=args.storage,
                              sampler=optuna.samplers.TPESampler(seed=args.sampler_seed))

    def objective(trial):
        return evaluate(suggest_params(trial), u, d, args.seeds)

    # A diverging network (NumericalError) fails its trial; the study goes on.
    study.optimize(objective, n_trials=args.trials, catch=(neurohex.NumericalError,))


def cmd_best(args):
    study = optuna.load_study(study_name=args.study, storage=args.storage)
    done = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    print(f"{len(done)} complete trials; best median NRMSE {study.best_value:.4f} with")
    for k, v in study.best_params.items():
        print(f"  {k} = {v}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("create", "work", "best"):
        s = sub.add_parser(name)
        s.add_argument("--storage", required=True,
                       help="sqlite:///file.db (one machine) or postgresql://... (many)")
        s.add_argument("--study", default="neurohex-fm")
        if name == "work":
            s.add_argument("--trials", type=int, default=20, help="trials of this worker")
            s.add_argument("--seeds", type=int, default=3, help="network seeds per trial")
            s.add_argument("--sampler-seed", type=int, default=None,
                           help="seed of this worker's TPE sampler (different per worker)")
            s.add_argument("--data", type=pathlib.Path, default=DEFAULT_DATA)
            s.add_argument("--series", default="4000", help="4000, 4900, 4000_noise, 4900_noise")
            s.add_argument("--length", type=int, default=0, help="use only the first N samples")
    args = parser.parse_args(argv)
    {"create": cmd_create, "work": cmd_work, "best": cmd_best}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
