"""Fig. 3: held-out NRMSE vs spectral radius and vs reservoir size, with and without IP.
CSV columns: sweep, value, ip, trial, nrmse, mse."""
import statistics

from common import args, plt, read_rows, save

SWEEPS = [("spectral_radius", "spectral radius ρ (N = 30, leak 0.9)"),
          ("size", "reservoir size N (ρ = 0.95, leak 0.3)")]
IP_CURVES = (("off", "o-", "IP off"), ("on", "s--", "IP Gaussian σ 0.05, first half"))


def quartiles(values):
    values = sorted(values)
    if len(values) < 2:
        return values[0], values[0], values[0]
    q = statistics.quantiles(values, n=4, method="inclusive")
    return q[0], statistics.median(values), q[2]


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, (sweep, label) in zip(axes, SWEEPS):
        for ip, style, name in IP_CURVES:
            pts = {}
            for r in rows:
                if r["sweep"] == sweep and r["ip"] == ip:
                    pts.setdefault(float(r["value"]), []).append(float(r["nrmse"]))
            xs = sorted(pts)
            if not xs:
                continue
            q = [quartiles(pts[x]) for x in xs]
            ax.plot(xs, [m for _, m, _ in q], style, label=f"{name} (median)")
            ax.fill_between(xs, [lo for lo, _, _ in q], [hi for _, _, hi in q], alpha=0.2)
        ax.set_xlabel(label)
        ax.set_ylabel("held-out NRMSE (RMSE / std of target)")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    save(fig, png)


if __name__ == "__main__":
    main()
