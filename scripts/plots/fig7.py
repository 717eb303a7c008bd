"""Fig. 7: snapshots of one run side by side.
CSV columns: scenario, step, time_s, file (PNG next to the CSV), success."""
import os

import matplotlib.image as mpimg

from common import args, plt, read_rows, save


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    base = os.path.dirname(os.path.abspath(csv_path))
    fig, axes = plt.subplots(1, len(rows), figsize=(3.2 * len(rows), 2.8), squeeze=False)
    for ax, r in zip(axes[0], rows):
        ax.imshow(mpimg.imread(os.path.join(base, r["file"])))
        ax.set_title(f"{r['scenario']}: t = {float(r['time_s']):.1f} s (step {r['step']})",
                     fontsize=9)
        ax.axis("off")
    ok = rows and rows[0]["success"] == "1"
    fig.suptitle(f"{rows[0]['scenario'] if rows else ''} — {'success' if ok else 'no success'}")
    save(fig, png)


if __name__ == "__main__":
    main()
