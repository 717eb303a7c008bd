"""Two course runs side by side (neurohex run --scenario course ... --out DIR): the behaviour the
selector chose, the body's pitch, and one leg's foot signal, prediction and filtered error.

usage: course_pair.py DIR_A LABEL_A DIR_B LABEL_B LEG OUT.png
"""
import os
import sys

from common import column, plt, read_rows, save

GAITS = {0: "wave", 1: "tetrapod", 2: "caterpillar", 3: "tripod"}


def panel(axes, rows, label, leg):
    t = column(rows, "time_s")
    axes[0].plot(t, column(rows, "pitch_deg"), lw=0.7, color="tab:blue", label="pitch (deg)")
    axes[0].axhline(4, ls=":", color="gray", lw=0.6)
    axes[0].axhline(-4, ls=":", color="gray", lw=0.6)
    gait = axes[0].twinx()
    gait.step(t, column(rows, "gait", int), where="post", color="k", lw=1.0, label="gait")
    gait.set_yticks(list(GAITS), [GAITS[k] for k in GAITS], fontsize=7)
    axes[0].set_ylabel(f"{label}\npitch (deg)")
    axes[1].plot(t, column(rows, f"foot.{leg}"), lw=0.6, color="k", label="foot signal")
    axes[1].plot(t, column(rows, f"pred.{leg}"), lw=0.6, color="tab:orange", label="prediction")
    axes[1].plot(t, column(rows, f"error_filtered.{leg}"), lw=0.8, color="tab:red",
                 label="filtered error")
    axes[1].set_ylabel(leg)


def main():
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    dir_a, label_a, dir_b, label_b, leg, png = sys.argv[1:]
    fig, ax = plt.subplots(4, 1, figsize=(11, 8), sharex=True)
    for k, (d, label) in enumerate(((dir_a, label_a), (dir_b, label_b))):
        panel(ax[2 * k:2 * k + 2], read_rows(os.path.join(d, "series.csv")), label, leg)
    ax[0].legend(loc="upper left", fontsize=7)
    ax[1].legend(loc="upper left", fontsize=7, ncol=3)
    ax[-1].set_xlabel("time (s)")
    save(fig, png)


main()
