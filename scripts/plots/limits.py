"""Limits: widest gap / highest obstacle passed on every seed, per ablation.
CSV columns: scenario, ablation, limit_m, reference_length_m, ratio, non_monotonic, probes."""
from common import args, plt, read_rows, save


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    fig, axes = plt.subplots(1, len(scenarios), figsize=(5 * len(scenarios), 3.8), squeeze=False)
    for ax, s in zip(axes[0], scenarios):
        sel = [r for r in rows if r["scenario"] == s]
        names = [r["ablation"] for r in sel]
        values = [float(r["limit_m"]) * 100 if r["limit_m"] else 0.0 for r in sel]
        bars = ax.bar(names, values, color="tab:blue")
        ax.axhline(15, color="tab:red", linestyle="--", label="paper: 15 cm")
        for b, r in zip(bars, sel):
            txt = f"{float(r['ratio']) * 100:.0f} %" if r["ratio"] else "none"
            ax.text(b.get_x() + b.get_width() / 2, b.get_height(), txt, ha="center", va="bottom",
                    fontsize=8)
        what = "gap width" if s == "gap" else "obstacle height"
        ax.set_ylabel(f"widest {what} passed (cm)" if s == "gap" else f"highest {what} (cm)")
        ax.set_title(f"{s} (ratio of {float(sel[0]['reference_length_m']) * 100:.1f} cm)")
        ax.tick_params(axis="x", rotation=30)
        ax.set_ylim(0, max(values + [15]) * 1.2)
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(True, axis="y", alpha=0.3)
    save(fig, png)


if __name__ == "__main__":
    main()
