#!/usr/bin/env python3
"""Learning curves of the forward model: held-out NRMSE and readout-weight drift vs steps.

Trains a network online on the real AMOS-II recordings (first 2500 steps = one gait's training
period of the paper's protocol); at checkpoints, a frozen copy is scored on the held-out last
20 %. Per RLS setting (forgetting factor λ, initial covariance I/β, input scale) it reports the
NRMSE at 100, 300, 1000 and 2500 steps and the share of the readout's total change (from 0 to
its value at 2500 steps) made in the last 10 % of the steps — the convergence measure of the
reproduction report's Fig. 4 claim (converged = ≤ 10 %).

    PYTHONPATH=build/python python3 scripts/studies/fm_convergence.py \
        [--data DIR] [--seeds 10] [--out out/studies/convergence] [--sim-csv series.csv]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import esn_study as st  # noqa: E402
import neurohex as nh  # noqa: E402

STEPS = 2500            # steps per gait in the paper's sequential training
EVAL_FROM = 3200        # held-out part: the last 20 % of the 4000-step recording
CHECKPOINTS = [25, 50, 100, 150, 200, 300, 400, 600, 800, 1000, 1250, 1500, 2000, 2250, 2500]
TAIL = 0.1              # the last 10 % of the training steps

SETTINGS = {
    "λ 0.99 (default)": {},
    "λ 0.995": {"rls_forgetting": 0.995},
    "λ 0.999": {"rls_forgetting": 0.999},
    "λ 1 (no forgetting)": {"rls_forgetting": 1.0},
    "λ 0.999, β 1": {"rls_forgetting": 0.999, "rls_beta": 1.0},
    "λ 0.999, β 1e-8": {"rls_forgetting": 0.999, "rls_beta": 1e-8},
    "λ 1, β 1e-8": {"rls_forgetting": 1.0, "rls_beta": 1e-8},
    "λ 0.99, input scale 0.5": {"input_scale": 0.5},
    "λ 0.999, input scale 0.5": {"rls_forgetting": 0.999, "input_scale": 0.5},
}


def curve(u, d, seed, params, steps=STEPS, eval_from=None):
    """NRMSE at each checkpoint and the readout weights after every step."""
    eval_from = eval_from or nh.train_length(len(u), st.TRAIN_FRACTION)
    esn = nh.Reservoir(seed=seed, **params)
    scores, weights = {}, np.zeros((steps + 1, esn.size))
    for t in range(steps):
        esn.train(u[t], d[t])
        weights[t + 1] = esn.readout_weights[0]
        if t + 1 in CHECKPOINTS:
            frozen = nh.Reservoir.from_json(esn.to_json())
            frozen.learning = False
            frozen.run(u[steps:eval_from])  # continue the input up to the held-out part
            scores[t + 1] = nh.nrmse(frozen.run(u[eval_from:]), d[eval_from:])
    return scores, weights


def moved_share(weights):
    tail = int(round(len(weights) * (1 - TAIL)))
    total = np.linalg.norm(weights[-1] - weights[0])
    return float(np.linalg.norm(weights[-1] - weights[tail]) / total) if total > 0 else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="folder of the real recordings")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--out", default="out/studies/convergence")
    ap.add_argument("--sim-csv", help="series.csv of a `neurohex run` (simulated R1 leg)")
    a = ap.parse_args()
    if a.seeds < 1:
        sys.exit("--seeds must be at least 1")
    series = {"real 4000": st.real_series(st.data_dir(a.data))}
    if a.sim_csv:
        series["simulated R1"] = st.sim_series(a.sim_csv)
    os.makedirs(a.out, exist_ok=True)
    rows, curves = [], {}
    for data, (u, d) in series.items():
        for name, params in SETTINGS.items():
            per_seed = []
            for seed in range(1, a.seeds + 1):
                scores, w = curve(u, d, seed, params)
                share = moved_share(w)
                per_seed.append((scores, share, np.abs(w[-1]).max()))
                for step, s in scores.items():
                    rows.append(f"{data},{name},{seed},{step},{s:.6g},{share:.6g}")
            curves[(data, name)] = per_seed
        print(f"{data}: done", file=sys.stderr, flush=True)
    base = os.path.join(a.out, "fm_convergence")
    with open(base + ".csv", "w") as f:
        f.write("data,setting,seed,step,nrmse,moved_share_last10\n" + "\n".join(rows) + "\n")
    lines = []
    for data in series:
        lines += [f"{data}: median over seeds of the held-out NRMSE after t online steps, the "
                  f"share of the readout's change made in the last 10 % of {STEPS} steps, and "
                  "the largest |W_out|.", "",
                  "| RLS setting | t = 100 | 300 | 1000 | 2500 | moved in last 10 % | max abs W_out |",
                  "|---|---|---|---|---|---|---|"]
        for name in SETTINGS:
            ps = curves[(data, name)]
            med = lambda k: np.median([p[0][k] for p in ps])  # noqa: E731
            lines.append(f"| {name} | {med(100):.3f} | {med(300):.3f} | {med(1000):.3f} | "
                         f"{med(2500):.3f} | {100 * np.median([p[1] for p in ps]):.0f} % | "
                         f"{np.median([p[2] for p in ps]):.3g} |")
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
            ps = curves[(data, name)]
            axes[0][i].plot(CHECKPOINTS, [np.median([p[0][k] for p in ps]) for k in CHECKPOINTS],
                            marker="o", ms=3, label=name)
        axes[0][i].set_xscale("log")
        axes[0][i].set_yscale("log")
        axes[0][i].set_xlabel("online training steps")
        axes[0][i].set_ylabel("held-out NRMSE (median over seeds)")
        axes[0][i].set_title(data)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(base + ".png", dpi=110)


if __name__ == "__main__":
    main()
