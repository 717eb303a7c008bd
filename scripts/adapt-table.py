"""Markdown table of scripts/adapt-study's JSON files: changes x variants (medians of seeds).
usage: adapt-table.py out/adapt/*.json"""
import json
import sys


def worst(legs, names):
    v = [legs[n] for n in names if legs.get(n) is not None]
    return f"{max(v):.2f}" if v else "—"


print("| change | variant | changed legs: before | first 10 s | last 10 s | all legs, last 10 s |"
      " readapt_s (seeds re-adapted) | events/min before | events/min last 30 s | distance_m |")
print("|---|---|---|---|---|---|---|---|---|---|")
for path in sys.argv[1:]:
    j = json.load(open(path))
    legs = j["changed_legs"]
    allv = ["R1", "R2", "R3", "L1", "L2", "L3"]
    for name, v in j["variants"].items():
        per = v.get("per_seed", [v])
        n_ok = sum(1 for p in per if p["readapt_s"] is not None)
        ra = "never" if v["readapt_s"] is None else f"{v['readapt_s']:.1f}"
        print(f"| `{' '.join(j['changes'])}` | {name} | {worst(v['nrmse_before'], legs)} | "
              f"{worst(v['nrmse_first_10s'], legs)} | {worst(v['nrmse_last_10s'], legs)} | "
              f"{worst(v['nrmse_last_10s'], allv)} | {ra} ({n_ok}/{len(per)}) | "
              f"{v['events_per_min_before']:.1f} | {v['events_per_min_after']:.1f} | "
              f"{v['distance_m']:.2f} |")
