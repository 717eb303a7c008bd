#!/usr/bin/env python3
"""Markdown tables from the sweeps of scripts/results.

usage: results_table.py OUT_DIR VARIANT...   (reads OUT_DIR/<variant>-<ablation>/results.csv)
"""
import csv
import os
import sys

ABLATIONS = ["full", "pure_cpg", "no_reflexes", "no_backbone", "template"]


def load(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def cell(rows):
    if not rows:
        return "—"
    ok = [r for r in rows if r.get("success") == "true"]
    times = sorted(float(r["success_time_s"]) for r in ok if r.get("success_time_s"))
    text = f"{len(ok)}/{len(rows)}"
    if times:
        text += f", {times[len(times) // 2]:.0f} s"
    return text


def main():
    out, variants = sys.argv[1], sys.argv[2:]
    print("| scenario | " + " | ".join(ABLATIONS) + " |")
    print("|---|" + "---|" * len(ABLATIONS))
    for v in variants:
        cells = [cell(load(os.path.join(out, f"{v}-{a}", "results.csv"))) for a in ABLATIONS]
        print(f"| {v} | " + " | ".join(cells) + " |")
    print()
    print("Each cell: successes / runs, median time to success. Per run (seed: success, time, distance):")
    print()
    print("| scenario | ablation | seed | success | time_s | distance_m | flipped |")
    print("|---|---|---|---|---|---|---|")
    for v in variants:
        for a in ABLATIONS:
            for r in load(os.path.join(out, f"{v}-{a}", "results.csv")):
                t = r.get("success_time_s") or ""
                t = f"{float(t):.1f}" if t else "—"
                print(f"| {v} | {a} | {r['seed']} | {r.get('success')} | {t} | "
                      f"{float(r['distance_m']):.2f} | {r.get('flipped')} |")


if __name__ == "__main__":
    main()
