"""Fig. 4: R1's readout weights during sequential training, one panel per output (gait).
CSV columns: step, gait, output, w0 … w(N−1)."""
from common import args, plt, read_rows, save

GAITS = ["wave", "tetrapod", "caterpillar"]


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    wcols = [k for k in rows[0] if k.startswith("w")] if rows else []
    outputs = sorted({int(r["output"]) for r in rows})
    fig, axes = plt.subplots(len(outputs), 1, figsize=(10, 2.6 * len(outputs)), sharex=True,
                             squeeze=False)
    # gait changes: the first step logged for each gait
    starts = {}
    for r in rows:
        starts.setdefault(r["gait"], int(r["step"]))
    for ax, out in zip(axes[:, 0], outputs):
        sel = [r for r in rows if int(r["output"]) == out]
        steps = [int(r["step"]) for r in sel]
        for k in wcols:
            ax.plot(steps, [float(r[k]) for r in sel], linewidth=0.7)
        for gait, s in starts.items():
            ax.axvline(s, color="k", linestyle=":", linewidth=0.8)
            ax.text(s, ax.get_ylim()[1], f" {gait}", va="top", fontsize=8)
        name = GAITS[out] if out < len(GAITS) else str(out)
        ax.set_ylabel(f"weight (output {name})")
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("training step (1 step = 1/27 s)")
    fig.suptitle(f"R1 readout weights ({len(wcols)} per output) during sequential training")
    save(fig, png)


if __name__ == "__main__":
    main()
