"""Fig. 5: R1's input (CTr efference copy), target (foot signal) and prediction per gait.
CSV columns: gait, step, time_s, input, target, prediction."""
from common import args, plt, read_rows, save


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    gaits = list(dict.fromkeys(r["gait"] for r in rows))
    fig, axes = plt.subplots(len(gaits), 1, figsize=(10, 2.6 * len(gaits)), squeeze=False)
    for ax, g in zip(axes[:, 0], gaits):
        sel = [r for r in rows if r["gait"] == g]
        t = [float(r["time_s"]) for r in sel]
        ax.plot(t, [float(r["input"]) for r in sel], label="input (CTr efference copy)", alpha=0.7)
        ax.plot(t, [float(r["target"]) for r in sel], label="target (foot signal)", linewidth=1.5)
        ax.plot(t, [float(r["prediction"]) for r in sel], "--", label="prediction")
        ax.set_title(g)
        ax.set_ylabel("signal (a.u.)")
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time (s)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    save(fig, png)


if __name__ == "__main__":
    main()
