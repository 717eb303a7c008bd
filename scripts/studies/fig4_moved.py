#!/usr/bin/env python3
"""Readout convergence of `neurohex train`: per gait, the share of the active output's total
weight change (first to last logged step of that gait) made in the last 10 % of its logged
steps — the measure of the reproduction report's Fig. 4 claim (converged = ≤ 10 %).

    /usr/bin/python3 scripts/studies/fig4_moved.py out/weights.json.weights.csv [more.csv ...]
"""
import csv
import sys

import numpy as np

GAITS = ["wave", "tetrapod", "caterpillar"]  # output index = position (the trained gaits)


def moved_shares(path):
    rows = {g: [] for g in GAITS}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["gait"] in rows and int(r["output"]) == GAITS.index(r["gait"]):
                rows[r["gait"]].append([float(r[f"w{k}"]) for k in range(len(r) - 3)])
    out = {}
    for g, ws in rows.items():
        if len(ws) < 10:
            continue
        w = np.array(ws)
        tail = len(w) - max(1, len(w) // 10)
        total = np.linalg.norm(w[-1] - w[0])
        out[g] = float(np.linalg.norm(w[-1] - w[tail]) / total) if total > 0 else 0.0
    return out


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        s = moved_shares(p)
        print(p + ": " + ", ".join(f"{g} {100 * v:.0f} %" for g, v in s.items()) +
              f"; worst {100 * max(s.values()):.0f} %")
