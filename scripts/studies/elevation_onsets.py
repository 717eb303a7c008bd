#!/usr/bin/env python3
"""Elevation-reflex onsets of `neurohex run` series: how many start with the foot still loaded.

For each series.csv: the elevation onsets per leg (elevate.<leg> rising), how many of them start
while the foot signal is still loaded (foot.<leg> < -0.5), the swing step at which they trigger
(steps since the leg's stance flag fell) and the filtered error at swing onset (the stance's
error carried into the swing by the slow filter).

    /usr/bin/python3 scripts/studies/elevation_onsets.py RUN/series.csv [more ...]
"""
import csv
import statistics
import sys

LEGS = ["R1", "R2", "R3", "L1", "L2", "L3"]
LOADED = -0.5  # foot signal below this = the foot still carries load (-1 loaded, +1 free)


def onsets(path):
    rows = list(csv.DictReader(open(path)))
    total = {leg: 0 for leg in LEGS}
    loaded = {leg: 0 for leg in LEGS}
    steps, bias = [], []
    was_elevated = {leg: False for leg in LEGS}
    was_stance = {leg: True for leg in LEGS}
    swing_start = {leg: None for leg in LEGS}
    for i, r in enumerate(rows):
        for leg in LEGS:
            stance = float(r["stance." + leg]) > 0.5
            if was_stance[leg] and not stance:
                swing_start[leg] = i
            was_stance[leg] = stance
            elevated = float(r["elevate." + leg]) > 0.5
            if elevated and not was_elevated[leg]:
                total[leg] += 1
                loaded[leg] += float(r["foot." + leg]) < LOADED
                if swing_start[leg] is not None:
                    steps.append(i - swing_start[leg])
                    bias.append(float(rows[swing_start[leg]]["error_filtered." + leg]))
            was_elevated[leg] = elevated
    return total, loaded, steps, bias


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        total, loaded, steps, bias = onsets(path)
        legs = " ".join(f"{leg} {loaded[leg]}/{total[leg]}" for leg in LEGS)
        step = statistics.median(steps) if steps else float("nan")
        e = statistics.median(bias) if bias else float("nan")
        print(f"{path}: {sum(total.values())} onsets, {sum(loaded.values())} with the foot still "
              f"loaded ({legs}); trigger at swing step {step:g} (median); filtered error at "
              f"swing onset {e:.2f} (median)")


if __name__ == "__main__":
    main()
