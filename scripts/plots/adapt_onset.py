"""One leg through a change's onset (neurohex adapt --series DIR): foot signal d and prediction,
filtered error, gate and learning, reflex events; gated against frozen.

usage: adapt_onset.py DIR LEG ONSET_S TITLE OUT.png [SEED]
"""
import os
import sys

from common import column, plt, read_rows, save


def panel(axes, rows, leg, label, onset):
    t = column(rows, "t_s")
    axes[0].plot(t, column(rows, f"d.{leg}"), lw=0.8, color="k", label="foot signal d")
    axes[0].plot(t, column(rows, f"pred.{leg}"), lw=0.8, color="tab:orange", label="prediction")
    axes[0].set_ylabel(f"{label}\n{leg}")
    axes[1].plot(t, column(rows, f"ebar.{leg}"), lw=0.8, color="tab:red", label="filtered error ē")
    axes[1].axhline(0.45, ls=":", color="gray", lw=0.6)
    axes[1].axhline(-0.45, ls=":", color="gray", lw=0.6)
    gate = column(rows, f"gate.{leg}")
    axes[1].fill_between(t, -1.2, [-1.2 + 0.4 * g for g in gate], color="tab:green", alpha=0.5,
                         step="post", label="gate open")
    srch = [ti for ti, s, p in zip(t, column(rows, f"searching.{leg}"),
                                  [0] + column(rows, f"searching.{leg}")[:-1]) if s and not p]
    elev = [ti for ti, s, p in zip(t, column(rows, f"elevate.{leg}"),
                                  [0] + column(rows, f"elevate.{leg}")[:-1]) if s and not p]
    axes[1].plot(srch, [1.1] * len(srch), "v", ms=3, color="tab:blue", label="searching onset")
    axes[1].plot(elev, [1.1] * len(elev), "^", ms=3, color="tab:purple", label="elevation onset")
    axes[1].set_ylim(-1.3, 1.3)
    for a in axes:
        a.axvline(onset, color="gray", lw=1)


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    folder, leg, onset, title, png = sys.argv[1:6]
    seed = sys.argv[6] if len(sys.argv) > 6 else "1"
    onset = float(onset)
    fig, ax = plt.subplots(4, 1, figsize=(10, 7), sharex=True)
    for k, variant in enumerate(("gated", "frozen")):
        rows = read_rows(os.path.join(folder, f"{variant}-seed{seed}.csv"))
        panel(ax[2 * k:2 * k + 2], rows, leg, variant, onset)
    ax[0].legend(loc="upper right", fontsize=7)
    ax[1].legend(loc="upper left", fontsize=7, ncol=4)
    ax[0].set_title(title)
    ax[-1].set_xlabel("time (s)")
    save(fig, png)


main()
