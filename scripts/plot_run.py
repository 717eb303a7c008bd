#!/usr/bin/env python3
"""Plots the adaptive signals of one `neurohex run` (the paper's Fig. 6 layout) from series.csv.

usage: plot_run.py SERIES_CSV OUT_PNG [LEG]
Panels: foot signal and prediction, filtered error with A and A_prev, the BJ command and angle,
and the leg's TC/CTr/FTi angles, all against time.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(rows, name, scale=1.0):
    return [float(r[name]) * scale for r in rows]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    path, out = sys.argv[1], sys.argv[2]
    leg = sys.argv[3] if len(sys.argv) > 3 else "R1"
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or f"pred.{leg}" not in rows[0]:
        sys.exit(f"{path}: no adaptive columns (pred.{leg}); was the run adaptive?")
    t = column(rows, "time_s")
    deg = 180.0 / math.pi
    fig, ax = plt.subplots(4, 1, figsize=(11, 10), sharex=True)
    ax[0].plot(t, column(rows, f"foot.{leg}"), label=f"foot signal d ({leg})")
    ax[0].plot(t, column(rows, f"pred.{leg}"), label="forward-model prediction")
    ax[0].set_ylabel("signal [-1, 1]")
    ax[1].plot(t, column(rows, f"error_filtered.{leg}"), label="filtered error ē")
    ax2 = ax[1].twinx()
    ax2.plot(t, column(rows, f"A.{leg}"), "C2", label="A (stance drive)")
    ax2.plot(t, column(rows, f"A_prev.{leg}"), "C3", label="A_prev")
    ax2.set_ylabel("drive")
    ax[1].set_ylabel("error")
    ax2.legend(loc="upper right")
    ax[2].plot(t, column(rows, "bj.command_deg"), label="BJ command")
    ax[2].plot(t, column(rows, "angle.BJ", deg), label="BJ angle")
    ax[2].set_ylabel("backbone [deg]")
    for j in ("TC", "CTr", "FTi"):
        ax[3].plot(t, column(rows, f"angle.{leg}.{j}", deg), label=f"{leg} {j}")
    ax[3].set_ylabel("joint angle [deg]")
    ax[3].set_xlabel("time [s]")
    for a in (ax[0], ax[1], ax[2], ax[3]):
        a.legend(loc="upper left", fontsize=8)
        a.grid(alpha=0.3)
    fig.suptitle(f"{path}: adaptive signals of {leg}")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
