#!/usr/bin/env python3
"""Is a 30-neuron forward model as good as a 100-neuron one, and what makes the difference?

For each reservoir setting (input scale, leak, spectral radius, IP) and size N, trains fresh
networks (seeds 1..S) on the real AMOS-II recordings (and optionally a simulated R1 leg) and
records the held-out NRMSE and how many independent directions the reservoir state uses: the
participation ratio (Σλ)²/Σλ² of the eigenvalues λ of the state covariance on the held-out part.

    PYTHONPATH=build/python python3 scripts/studies/fm_size.py \
        [--data DIR] [--seeds 10] [--out out/studies/size] [--sim-csv series.csv]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import esn_study as st  # noqa: E402
import neurohex as nh  # noqa: E402

SIZES = [10, 20, 30, 50, 100]

SETTINGS = {
    "default (input 0.1, leak 0.9)": {},
    "input scale 0.3": {"input_scale": 0.3},
    "input scale 1": {"input_scale": 1.0},
    "leak 0.3 (the robot's)": {"leak": 0.3},
    "leak 0.3, input scale 0.3": {"leak": 0.3, "input_scale": 0.3},
    "IP gaussian σ0.05 warmup_first": {"ip_rule": "gaussian", "ip_gaussian_std": 0.05,
                                       "ip_eta": 2e-3, "ip_schedule": "warmup_first",
                                       "ip_warmup_steps": 1600},
}


def evaluate(u, d, seed, size, params):
    n = nh.train_length(len(u), st.TRAIN_FRACTION)
    esn = nh.Reservoir(seed=seed, size=size, **params)
    esn.fit(u[:n], d[:n])
    esn.learning = False
    pred, states = esn.run(u[n:], return_states=True)
    ev = np.clip(np.linalg.eigvalsh(np.cov(states.T)), 0.0, None)
    return nh.nrmse(pred, d[n:]), float(ev.sum() ** 2 / (ev * ev).sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="folder of the real recordings")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--out", default="out/studies/size")
    ap.add_argument("--sim-csv", help="series.csv of a `neurohex run` (simulated R1 leg)")
    a = ap.parse_args()
    if a.seeds < 1:
        sys.exit("--seeds must be at least 1")
    series = {"real 4000": st.real_series(st.data_dir(a.data))}
    if a.sim_csv:
        series["simulated R1"] = st.sim_series(a.sim_csv)
    os.makedirs(a.out, exist_ok=True)
    rows, med = [], {}
    for data, (u, d) in series.items():
        for name, params in SETTINGS.items():
            for size in SIZES:
                r = np.array([evaluate(u, d, s, size, params) for s in range(1, a.seeds + 1)])
                med[(data, name, size)] = (np.median(r[:, 0]), np.median(r[:, 1]))
                rows += [f"{data},{name},{size},{s + 1},{x[0]:.6g},{x[1]:.6g}"
                         for s, x in enumerate(r)]
        print(f"{data}: done", file=sys.stderr, flush=True)
    base = os.path.join(a.out, "fm_size")
    with open(base + ".csv", "w") as f:
        f.write("data,setting,size,seed,nrmse,participation_ratio\n" + "\n".join(rows) + "\n")
    lines = []
    for data in series:
        lines += [f"{data}: median held-out NRMSE (participation ratio of the state) per size N.",
                  "", "| setting | " + " | ".join(f"N = {n}" for n in SIZES) +
                  " | N=30 − N=100 |", "|---" * (len(SIZES) + 2) + "|"]
        for name in SETTINGS:
            cells = [f"{med[(data, name, n)][0]:.3f} ({med[(data, name, n)][1]:.1f})"
                     for n in SIZES]
            gap = med[(data, name, 30)][0] - med[(data, name, 100)][0]
            lines.append(f"| {name} | " + " | ".join(cells) + f" | {gap:+.3f} |")
        lines.append("")
    text = "\n".join(lines)
    with open(base + ".md", "w") as f:
        f.write(text + "\n")
    print(text)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(series), figsize=(6.5 * len(series), 4.2), squeeze=False)
    for i, data in enumerate(series):
        for name in SETTINGS:
            axes[0][i].plot(SIZES, [med[(data, name, n)][0] for n in SIZES], marker="o", ms=3,
                            label=name)
        axes[0][i].set_yscale("log")
        axes[0][i].set_xlabel("reservoir size N")
        axes[0][i].set_ylabel("held-out NRMSE (median over seeds)")
        axes[0][i].set_title(data)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(base + ".png", dpi=110)


if __name__ == "__main__":
    main()
