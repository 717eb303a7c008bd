"""Shared helpers of the reproduce plots: CSV reading and a headless matplotlib."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    """The CSV at `path` as a list of dicts (header row = keys)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows, key, cast=float):
    return [cast(r[key]) for r in rows]


def args():
    """(csv path, png path) from the command line."""
    if len(sys.argv) != 3:
        sys.exit(f"usage: {sys.argv[0]} DATA.csv OUT.png")
    return sys.argv[1], sys.argv[2]


def save(fig, png):
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
