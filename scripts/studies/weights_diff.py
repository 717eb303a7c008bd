#!/usr/bin/env python3
"""Where two `neurohex train` weights files differ, and a file with one's reservoir start state.

A run starts each leg's reservoir from the state x saved at the end of training (`state.x`),
so two files whose weights agree bit for bit can still start the same run differently. This
prints, per leg, which parts differ (readout per gait output, covariance, reservoir weights,
IP gain and bias, state), and with --swap-state OUT writes B with the reservoir states of A.

    /usr/bin/python3 scripts/studies/weights_diff.py A.json B.json [--swap-state OUT.json]
"""
import argparse
import json


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--swap-state", metavar="OUT", help="write B with A's state.x per leg")
    args = ap.parse_args()
    a, b = json.load(open(args.a)), json.load(open(args.b))
    print("gaits:", a["gaits"], "|", b["gaits"])
    for leg, la in a["legs"].items():
        lb = b["legs"][leg]
        diffs = []
        for key, wa in la["weights"].items():
            wb = lb["weights"][key]
            if key in ("readout", "covariance"):
                shared = min(len(wa), len(wb))
                bad = [i for i in range(shared) if wa[i] != wb[i]]
                if bad:
                    diffs.append(f"{key} outputs {bad}")
            elif wa != wb:
                diffs.append(key)
        if la["state"]["x"] != lb["state"]["x"]:
            diffs.append("state.x")
        print(f"{leg}: " + (", ".join(diffs) if diffs else "identical (shared outputs)"))
        if args.swap_state:
            lb["state"]["x"] = la["state"]["x"]
    if args.swap_state:
        json.dump(b, open(args.swap_state, "w"))
        print("wrote", args.swap_state)


if __name__ == "__main__":
    main()
