#!/usr/bin/env python3
"""Plots the per-point success rate of a sweep from `neurohex sweep report DIR`'s points.csv.

usage: plot_sweep.py POINTS_CSV OUT_PNG
x: the first swept parameter; one line per combination of the other parameters; y: the share
of seeds that succeeded (and, on a second axis, the median success time).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIXED = ["runs", "judged", "successes", "success_rate", "median_success_time_s"]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no points")
    params = [k for k in rows[0] if k not in FIXED]
    if not params:
        sys.exit(f"{sys.argv[1]}: the sweep has no parameters (only seeds)")
    x_key, others = params[0], params[1:]
    lines = {}
    for r in rows:
        label = ", ".join(f"{k}={r[k]}" for k in others) or "success rate"
        lines.setdefault(label, []).append(r)
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, rs in lines.items():
        rs = [r for r in rs if r["success_rate"] != ""]
        rs.sort(key=lambda r: float(r[x_key]))
        ax.plot([float(r[x_key]) for r in rs], [float(r["success_rate"]) for r in rs], "o-",
                label=label)
    ax.set_xlabel(x_key)
    ax.set_ylabel("share of seeds that succeeded")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{sys.argv[1]}: success rate per point")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
