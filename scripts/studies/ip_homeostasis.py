#!/usr/bin/env python3
"""Does intrinsic plasticity (IP) make the forward model insensitive to its spectral radius?

For each IP setting below and each spectral radius, trains fresh 30-neuron networks (seeds
1..S) on the real AMOS-II recordings (and optionally a simulated R1 leg) and records the
held-out NRMSE and where IP left the network: the effective spectral radius (of the mean
linearisation diag(a·(1 − y²))·W), the mean gain a and the spread of the neuron outputs.

    PYTHONPATH=build/python python3 scripts/studies/ip_homeostasis.py \
        [--data DIR] [--seeds 10] [--out out/studies/ip] [--sim-csv series.csv] \
        [--settings NAME,NAME] [--set leak=0.3]

Writes OUT/ip_homeostasis.csv (one row per run), OUT/ip_homeostasis.md (median table) and
OUT/ip_homeostasis.png (NRMSE and effective radius against the spectral radius).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import esn_study as st  # noqa: E402

RADII = [0.1, 0.3, 0.5, 0.7, 0.9, 0.95, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]
FLAT_FROM = 0.95  # the paper's claim: flat for spectral radius ≥ ~0.95

# name → (Reservoir keyword arguments, unsupervised IP passes over the training input first)
SETTINGS = {
    "off": ({}, 0),
    # the library's IP default: Weibull k = 2, λ_W = 0.3, η = 5e-4 during the first 800 steps
    "weibull k2 warm-up 800": ({"ip_rule": "weibull"}, 0),
    # the same target, adapted to convergence (5 passes at η = 2e-3, then frozen)
    "weibull k2 converged": ({"ip_rule": "weibull", "ip_eta": 2e-3}, 5),
    # Schrauwen et al.'s Gaussian with their σ = 0.2, converged
    "gaussian σ0.2 converged": ({"ip_rule": "gaussian", "ip_eta": 2e-3}, 5),
    # a narrow Weibull (k = 10, λ_W = 0.5: y centred near 0, spread ≈ 0.1), converged
    "weibull k10 λ0.5 converged": ({"ip_rule": "weibull", "ip_weibull_shape": 10.0,
                                    "ip_weibull_scale": 0.5, "ip_eta": 2e-3}, 5),
    # a narrow Gaussian σ = 0.05, as a model parameter: IP alone for the first 1600 training
    # steps at η = 2e-3, then the readout trains on the other 1600 (no pre-passes)
    "gaussian σ0.05 warmup_first 1600": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05,
                                          "ip_eta": 2e-3, "ip_schedule": "warmup_first",
                                          "ip_warmup_steps": 1600}, 0),
    # the same target adapted to convergence by 5 unsupervised passes instead
    "gaussian σ0.05 converged": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05,
                                  "ip_eta": 2e-3}, 5),
    # which of gain a and bias b does the work: the same setting with b held at 0 (gain only)
    # or a held at 1 (bias only), through their clamping bounds
    "gaussian σ0.05 warmup_first gain only": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05,
                                                "ip_eta": 2e-3, "ip_schedule": "warmup_first",
                                                "ip_warmup_steps": 1600,
                                                "ip_max_abs_bias": 1e-12}, 0),
    "gaussian σ0.05 warmup_first bias only": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05,
                                                "ip_eta": 2e-3, "ip_schedule": "warmup_first",
                                                "ip_warmup_steps": 1600, "ip_min_gain": 0.999999,
                                                "ip_max_gain": 1.000001}, 0),
    # the same target with the default schedule (η = 5e-4, 800 steps): not converged
    "gaussian σ0.05 warm-up 800": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05}, 0),
    # the same target, learning rate too high for σ² (η/σ² = 2): the gains collapse
    "gaussian σ0.05 η5e-3": ({"ip_rule": "gaussian", "ip_gaussian_std": 0.05, "ip_eta": 5e-3,
                              "ip_schedule": "warmup_first", "ip_warmup_steps": 1600}, 0),
}


def run(series, seeds, settings):
    rows = []
    for data_name, (u, d) in series.items():
        for name, (params, passes) in settings.items():
            for sr in RADII:
                for seed in range(1, seeds + 1):
                    score, diag = st.evaluate(u, d, seed, ip_passes=passes,
                                              with_diagnostics=True, spectral_radius=sr,
                                              **params)
                    rows.append({"data": data_name, "setting": name, "spectral_radius": sr,
                                 "seed": seed, "nrmse": score, **diag})
        print(f"{data_name}: done", file=sys.stderr, flush=True)
    return rows


def medians(rows, data, setting, key):
    return [st.quartiles([r[key] for r in rows if r["data"] == data and r["setting"] == setting
                          and r["spectral_radius"] == sr])[0] for sr in RADII]


def table(rows, series, settings):
    out = []
    for data in series:
        out.append(f"Held-out NRMSE, median over seeds ({data}); last columns: spread (max − min) "
                   f"of the medians over SR ≥ {FLAT_FROM} and the median effective radius there.")
        out.append("")
        out.append("| IP setting | " + " | ".join(f"{r:g}" for r in RADII) +
                   " | spread ≥ 0.95 | eff. radius ≥ 0.95 |")
        out.append("|---" * (len(RADII) + 3) + "|")
        for name in settings:
            m = medians(rows, data, name, "nrmse")
            e = medians(rows, data, name, "effective_radius")
            hi = [v for v, r in zip(m, RADII) if r >= FLAT_FROM]
            eh = [v for v, r in zip(e, RADII) if r >= FLAT_FROM]
            out.append(f"| {name} | " + " | ".join(f"{v:.3f}" for v in m) +
                       f" | {max(hi) - min(hi):.3f} | {min(eh):.2f}–{max(eh):.2f} |")
        out.append("")
    return "\n".join(out)


def plot(rows, series, settings, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(series), 2, figsize=(13, 4.4 * len(series)), squeeze=False)
    colours = plt.get_cmap("tab10").colors
    for i, data in enumerate(series):
        for k, name in enumerate(settings):
            q = [st.quartiles([r["nrmse"] for r in rows if r["data"] == data and
                               r["setting"] == name and r["spectral_radius"] == sr])
                 for sr in RADII]
            med = [x[0] for x in q]
            style = "--" if k >= len(colours) else "-"
            line, = axes[i][0].plot(RADII, med, style, marker="o", ms=3, label=name,
                                    color=colours[k % len(colours)])
            if name.startswith(("off", "gaussian σ0.05 warmup_first 1600")):
                axes[i][0].fill_between(RADII, [x[1] for x in q], [x[2] for x in q],
                                        color=line.get_color(), alpha=0.15)
            axes[i][1].plot(RADII, medians(rows, data, name, "effective_radius"), style,
                            marker="o", ms=3, color=line.get_color())
        axes[i][0].set_yscale("log")
        axes[i][0].set_xlabel("spectral radius of W")
        axes[i][0].set_ylabel("held-out NRMSE (median, quartiles)")
        axes[i][0].set_title(f"{data}: error")
        axes[i][1].axhline(1.0, color="k", lw=0.6, ls="--")
        axes[i][1].set_xlabel("spectral radius of W")
        axes[i][1].set_ylabel("effective radius after IP")
        axes[i][1].set_title(f"{data}: where IP leaves the network")
    axes[0][1].legend(*axes[0][0].get_legend_handles_labels(), fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def read_rows(path):
    """Rows, series names and setting names of a CSV this script wrote."""
    import csv
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in r:
            if k not in ("data", "setting"):
                r[k] = float(r[k])
    series = list(dict.fromkeys(r["data"] for r in rows))
    settings = list(dict.fromkeys(r["setting"] for r in rows))
    return rows, series, settings


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="folder of the real recordings")
    ap.add_argument("--seeds", type=int, default=10, help="seeds 1..S per point (default 10)")
    ap.add_argument("--out", default="out/studies/ip", help="output folder")
    ap.add_argument("--sim-csv", help="series.csv of a `neurohex run` (simulated R1 leg)")
    ap.add_argument("--settings", help="comma-separated subset of the setting names")
    ap.add_argument("--replot", action="store_true",
                    help="only redraw OUT/ip_homeostasis.png and the table from the CSV")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a Reservoir keyword for every setting, e.g. leak=0.3 (repeatable)")
    a = ap.parse_args()
    if a.seeds < 1:
        sys.exit("--seeds must be at least 1")
    settings = SETTINGS
    if a.settings:
        names = a.settings.split(",")
        unknown = [n for n in names if n not in SETTINGS]
        if unknown:
            sys.exit(f"--settings: unknown {unknown}; valid: {list(SETTINGS)}")
        settings = {n: SETTINGS[n] for n in names}
    base_params = st.parse_sets(a.set)
    settings = {n: ({**base_params, **p}, k) for n, (p, k) in settings.items()}
    series = {"real 4000": st.real_series(st.data_dir(a.data))}
    if a.sim_csv:
        series["simulated R1"] = st.sim_series(a.sim_csv)
    os.makedirs(a.out, exist_ok=True)
    base = os.path.join(a.out, "ip_homeostasis")
    if a.replot:
        rows, series, settings = read_rows(base + ".csv")
        print(table(rows, series, settings))
        plot(rows, series, settings, base + ".png")
        return
    rows = run(series, a.seeds, settings)
    with open(base + ".csv", "w") as f:
        keys = list(rows[0])
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k])
                             for k in keys) + "\n")
    text = table(rows, series, settings)
    with open(base + ".md", "w") as f:
        f.write(text + "\n")
    print(text)
    plot(rows, series, settings, base + ".png")


if __name__ == "__main__":
    main()
