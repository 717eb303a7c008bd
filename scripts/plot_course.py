#!/usr/bin/env python3
"""Plots what `--gait auto` did along a course, from one run folder of
`neurohex run --scenario course --gait auto ... --out DIR`.

usage: plot_course.py RUN_DIR OUT_PNG
Panels against time: the rear segment's x with the sections (from summary.json), the gait
and backbone mode, the body pitch, the front legs' stance drives A_prev and the two range
signals, each with the selector's thresholds (config.yaml's gait_selector); vertical lines
mark the gait changes and their causes.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GAITS = {0: "wave", 1: "tetrapod", 2: "caterpillar", 3: "tripod"}
MODES = {0: "none", 1: "gap", 2: "climbing"}
COLOURS = {"flat": "#f2f2f2", "uneven": "#e0d3b8", "gap": "#9ecae1", "obstacle": "#fdae6b",
           "stairs": "#fdd0a2", "slope": "#c7e9c0"}


def selector_params(run_dir):
    """gait_selector.* from the run's resolved config.yaml (plain 'key: value' lines)."""
    out, inside = {}, False
    with open(os.path.join(run_dir, "config.yaml")) as f:
        for line in f:
            if line.startswith("gait_selector:"):
                inside = True
                continue
            if inside:
                if not line.startswith(" "):
                    break
                key, _, value = line.strip().partition(":")
                try:
                    out[key] = float(value)
                except ValueError:
                    pass
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run_dir, out = sys.argv[1], sys.argv[2]
    with open(os.path.join(run_dir, "series.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    p = selector_params(run_dir)
    t = [float(r["time_s"]) for r in rows]
    col = lambda name: [float(r[name]) for r in rows]  # noqa: E731
    fig, ax = plt.subplots(5, 1, figsize=(11, 11), sharex=True,
                           gridspec_kw={"height_ratios": [1.3, 0.8, 1, 1, 1]})
    # 1: where the rear CoM is, over the sections it walks
    x = col("x_m")
    for s in summary["terrain"]["sections"]:
        ax[0].axhspan(s["start_x_m"], s["end_x_m"], color=COLOURS.get(s["kind"], "#eee"))
        ax[0].text(t[0], (s["start_x_m"] + s["end_x_m"]) / 2, " " + s["kind"], va="center",
                   fontsize=8)
    ax[0].plot(t, x, "k", lw=1.2)
    ax[0].set_ylabel("rear CoM x (m)")
    ax[0].set_title(f"--gait auto on {summary['terrain'].get('course', 'course')}, seed "
                    f"{summary['seed']}: success {summary.get('success')} at "
                    f"{summary.get('success_time_s') or float('nan'):.1f} s")
    # 2: gait and backbone mode
    ax[1].step(t, col("gait"), where="post", label="gait")
    ax[1].step(t, [m + 4 for m in col("backbone_mode")], where="post", label="backbone mode")
    ax[1].set_yticks(list(GAITS) + [m + 4 for m in MODES])
    ax[1].set_yticklabels(list(GAITS.values()) + ["mode: " + v for v in MODES.values()],
                          fontsize=8)
    # 3: pitch with the thresholds
    ax[2].plot(t, col("pitch_deg"), lw=0.8)
    for v, label in [(p.get("pitch_enter_deg"), "climb: nose-up"),
                     (-p.get("gap_pitch_deg", 0), "gap: nose-down"),
                     (-p.get("pitch_level_deg", 0), "riser only above")]:
        if v is not None:
            ax[2].axhline(v, ls="--", lw=0.7, color="grey")
            ax[2].text(t[-1], v, " " + label, fontsize=7, va="center")
    ax[2].set_ylabel("pitch (deg, + nose up)")
    # 4: front legs' stance drives
    for leg in ("R1", "L1"):
        ax[3].plot(t, col("A_prev." + leg), lw=0.8, label="A_prev." + leg)
    ax[3].axhline(p.get("gap_enter", 0), ls="--", lw=0.7, color="grey")
    ax[3].set_ylabel("front A_prev")
    ax[3].legend(fontsize=7, loc="upper left")
    # 5: range signals
    ax[4].plot(t, col("range.left"), lw=0.7, label="left")
    ax[4].plot(t, col("range.right"), lw=0.7, label="right")
    ax[4].axhline(p.get("range_enter", 0), ls="--", lw=0.7, color="grey")
    ax[4].set_ylabel("range signal")
    ax[4].set_xlabel("time (s)")
    ax[4].legend(fontsize=7, loc="upper left")
    for i, ch in enumerate(summary.get("gait_changes", [])):
        for a in ax:
            a.axvline(ch["time_s"], color="r", lw=0.8, alpha=0.6)
        ax[1].text(ch["time_s"], 1.5 + 2.5 * (i % 2), f" → {ch['to']} ({ch['cause']})",
                   fontsize=7, color="r")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
