#!/usr/bin/env python3
"""Why one gait is faster than another: speed, step frequency, stride, TC sweep and reflex events.

For each `neurohex run` series.csv, from FROM seconds on (default 15, after the start-up): the
mean forward speed, the step frequency (stance onsets per leg and second), the stride (speed /
frequency), the TC joint's sweep (max − min of R1's measured angle, degrees) and per leg the
elevation and searching onsets (elevate.<leg> rising; off_ctr_deg.<leg> becoming non-zero).

    /usr/bin/python3 scripts/studies/gait_stats.py [--from 15] RUN/series.csv [more ...]
"""
import argparse
import csv
import math

LEGS = ["R1", "R2", "R3", "L1", "L2", "L3"]


def stats(path, start):
    rows = [r for r in csv.DictReader(open(path)) if float(r["time_s"]) >= start]
    span = float(rows[-1]["time_s"]) - float(rows[0]["time_s"])
    speed = (float(rows[-1]["x_m"]) - float(rows[0]["x_m"])) / span
    steps = {leg: 0 for leg in LEGS}
    elev = {leg: 0 for leg in LEGS}
    search = {leg: 0 for leg in LEGS}
    prev = None
    for r in rows:
        if prev is not None:
            for leg in LEGS:
                steps[leg] += float(prev["stance." + leg]) < 0.5 <= float(r["stance." + leg])
                elev[leg] += float(prev["elevate." + leg]) <= 0.5 < float(r["elevate." + leg])
                search[leg] += (abs(float(prev["off_ctr_deg." + leg])) <= 0.01 <
                                abs(float(r["off_ctr_deg." + leg])))
        prev = r
    freq = sum(steps.values()) / len(LEGS) / span
    tc = [float(r["angle.R1.TC"]) for r in rows]
    return speed, freq, speed / freq, math.degrees(max(tc) - min(tc)), elev, search


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from", dest="start", type=float, default=15.0)
    ap.add_argument("series", nargs="+")
    a = ap.parse_args()
    for path in a.series:
        speed, freq, stride, tc, elev, search = stats(path, a.start)
        print(f"{path}: {speed:.3f} m/s, {freq:.2f} steps/s, stride {stride:.3f} m, R1 TC sweep "
              f"{tc:.0f}°; elevations " + " ".join(f"{leg} {elev[leg]}" for leg in LEGS) +
              "; searching " + " ".join(f"{leg} {search[leg]}" for leg in LEGS))


if __name__ == "__main__":
    main()
