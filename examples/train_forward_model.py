#!/usr/bin/python3
"""Train a reservoir forward model on the real AMOS-II recordings and plot it (notebook style).

The recordings ($NEUROHEX_DATA_DIR/amos2-tetrapod-ctr-footcontact, see its README.md) pair the CTr
motor signal of one leg (input) with its preprocessed foot-contact signal (target), tetrapod
gait, 27 Hz. This script does what `neurohex fm eval` does, step by step from Python, and plots
the held-out prediction:

    PYTHONPATH=build/python /usr/bin/python3 examples/train_forward_model.py --out fm.png

Each "# %%" starts a cell (VS Code / Jupytext notebooks run them one by one).
"""

# %% Imports and arguments
import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import neurohex  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_DATA = pathlib.Path(
    os.environ.get("NEUROHEX_DATA_DIR", REPO.parent / "shared" / "data")
) / "amos2-tetrapod-ctr-footcontact"

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--data", type=pathlib.Path, default=DEFAULT_DATA, help="recordings folder")
parser.add_argument("--series", default="4000", help="4000, 4900, 4000_noise or 4900_noise")
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--train-fraction", type=float, default=0.8)
parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("forward_model.png"))
parser.add_argument("--save-model", type=pathlib.Path, help="also write the trained model (JSON)")
args = parser.parse_args()

# %% Load the real data (parsed exactly as the C++ tools parse it)
target_name = args.series.replace("_noise", "")
u = neurohex.read_series(str(args.data / f"InputData_{args.series}.txt"))
d = neurohex.read_series(str(args.data / f"TargetData_{target_name}.txt"))
n_train = neurohex.train_length(len(u), args.train_fraction)
print(f"{len(u)} samples; training on the first {n_train}, testing on {len(u) - n_train}")

# %% A reservoir with the paper's parameters (Table I): N = 30, ρ = 0.95, λ = 0.9
fm = neurohex.Reservoir(seed=args.seed, size=30, spectral_radius=0.95, leak=0.9)
print(fm)

# %% Online training, one RLS step per sample (a-priori predictions come back)
train_pred = fm.fit(u[:n_train], d[:n_train])
train_err = np.abs(train_pred - d[:n_train])

# %% Freeze and predict the held-out part
fm.learning = False
test_pred = fm.run(u[n_train:])
score = neurohex.nrmse(test_pred, d[n_train:])
print(f"held-out NRMSE {score:.4f} (neurohex fm eval --seed {args.seed} gives the same)")
if args.save_model:
    fm.save(str(args.save_model))
    print(f"model saved to {args.save_model}")

# %% Plot: the held-out window, and the training error over time
window = slice(0, min(300, len(test_pred)))
t = np.arange(len(test_pred))[window] * neurohex.CONTROL_STEP_S
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 6), constrained_layout=True)
ax1.plot(t, u[n_train:][window], color="0.6", lw=1, label="input: CTr signal")
ax1.plot(t, d[n_train:][window], color="k", lw=1.5, label="target: foot signal")
ax1.plot(t, test_pred[window], color="tab:red", lw=1.2, ls="--", label="reservoir prediction")
ax1.set(xlabel="time in the held-out part (s)", ylabel="signal",
        title=f"Forward model, held-out NRMSE {score:.3f} (seed {args.seed})")
ax1.legend(loc="upper right", fontsize=8)
kernel = np.ones(27) / 27  # one-second running mean
ax2.plot(np.arange(n_train) * neurohex.CONTROL_STEP_S, np.convolve(train_err, kernel, "same"))
ax2.set(xlabel="training time (s)", ylabel="|a-priori error|, 1 s mean", yscale="log",
        title="Online learning (RLS)")
fig.savefig(args.out, dpi=100)
print(f"plot written to {args.out}")
