"""Adaptation: one leg through a change's onset, gated learner against frozen reservoirs.
CSV columns: variant, leg, onset_s, time_s, d, prediction, error, searching, elevate, gate."""
from common import args, column, plt, read_rows, save

THRESHOLD = 0.45  # the reflexes' error threshold (the controller's default), dotted


def onsets(t, flags):
    """The times at which a 0/1 flag turns on."""
    return [ti for ti, f, p in zip(t, flags, [0] + flags[:-1]) if f and not p]


def panel(axes, rows, label):
    t = column(rows, "time_s")
    leg = rows[0]["leg"]
    axes[0].plot(t, column(rows, "d"), lw=0.8, color="k", label="foot signal d")
    axes[0].plot(t, column(rows, "prediction"), lw=0.8, color="tab:orange", label="prediction")
    axes[0].set_ylabel(f"{label}\n{leg}")
    axes[1].plot(t, column(rows, "error"), lw=0.8, color="tab:red", label="filtered error")
    for y in (THRESHOLD, -THRESHOLD):
        axes[1].axhline(y, ls=":", color="gray", lw=0.6)
    gate = column(rows, "gate", int)
    axes[1].fill_between(t, -1.2, [-1.2 + 0.4 * g for g in gate], color="tab:green", alpha=0.5,
                         step="post", label="gate open")
    for key, marker, color, name in (("searching", "v", "tab:blue", "searching onset"),
                                     ("elevate", "^", "tab:purple", "elevation onset")):
        on = onsets(t, column(rows, key, int))
        axes[1].plot(on, [1.1] * len(on), marker, ms=3, color=color, label=name)
    axes[1].set_ylim(-1.3, 1.3)
    onset = float(rows[0]["onset_s"])
    for a in axes:
        a.axvline(onset, color="gray", lw=1)


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    fig, ax = plt.subplots(4, 1, figsize=(10, 7), sharex=True)
    for k, variant in enumerate(("gated", "frozen")):
        mine = [r for r in rows if r["variant"] == variant]
        if mine:
            panel(ax[2 * k:2 * k + 2], mine, variant)
    ax[0].legend(loc="upper right", fontsize=7)
    ax[1].legend(loc="lower right", fontsize=7, ncol=4)
    ax[-1].set_xlabel("time (s)")
    save(fig, png)


if __name__ == "__main__":
    main()
