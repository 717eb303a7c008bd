#!/usr/bin/python3
"""The generated config probe: every numeric key of the resolved run config, in turn set to a
huge, a negative, a zero and a tiny value and to NaN, through a short `neurohex run`.

    tests/bad_inputs/config_probe.py --cli build/apps/neurohex/neurohex [--jobs 2] [--only KEY]

The keys are not listed by hand: the script runs `neurohex run` once with the defaults and walks
the `config.yaml` it saves (every number in it; of a list, its first item), so a key added to any
Params struct is probed without touching this file. Each case writes a config that sets only
that key, picks the scenario the key belongs to (`world.terrain.gap_*` runs `gap`, …) and runs

    neurohex run --scenario S --gait wave --learn --steps 3 --config case.yaml --out out

in its own empty folder, under a time limit (TIME_LIMIT_S) and an address-space limit
(MEMORY_LIMIT_BYTES, setrlimit). A case fails when the run
  - is killed by a signal or by the limits (a crash, a hang, memory exhaustion);
  - writes MuJoCo's MUJOCO_LOG.TXT or its "Press Enter" prompt, or anything on stdout;
  - prints a library's raw text on stderr (a leaked exception, MuJoCo compiler text);
  - exits with 2 without naming the key in its message (or, for a limit that depends on
    another key, such as a range's `lo_deg` moving past `bj_normal_deg`, a key of the config);
  - exits with 1 without a summary.json (an error, not a failed experiment: a run that became
    unstable or missed its goal in 3 steps writes its summary and exits 1, which is a result);
  - exits with 0 or 1 with status "ok" and a NaN or Inf anywhere in series.csv.
Exit status 0 when every case passes, 1 otherwise (each failure is listed).
"""
import argparse
import concurrent.futures
import math
import os
import resource
import shutil
import subprocess
import sys
import tempfile

import yaml

STEPS = "3"
TIME_LIMIT_S = 60  # a 3-step run takes ~0.1 s; only a hang or an enormous build gets here
MEMORY_LIMIT_BYTES = 2 << 30  # 2 GiB of address space (a default run needs ~300 MB)
# The values every numeric key gets (integers read 1e300 and NaN as bad text, which is tested
# too, so they get their own huge value).
FLOAT_VALUES = [1e300, -1.0, 0.0, 1e-300, float("nan")]
INT_VALUES = [2**31 - 1, -1, 0, 1, float("nan")]
LEAKS = ["[json.exception", "yaml-cpp", "filesystem error", "terminate called", "Segmentation",
         "Aborted", "Object name", "Press Enter", "MUJOCO_LOG", "std::bad_alloc", "basic_string"]
SCENARIO_OF_PREFIX = [("gap_", "gap"), ("platform_", "gap"), ("obstacle_", "obstacle"),
                      ("stairs_", "stairs"), ("uneven_", "uneven")]


def numeric_leaves(node, path=()):
    """(path, value) for every number in a parsed YAML tree; list items get their index."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from numeric_leaves(value, path + (key,))
    elif isinstance(node, list) and node:
        # the first item stands for the list (its items share one check; probing all of the
        # CPG's per-leg lists would triple the probe's time for no new case)
        yield from numeric_leaves(node[0], path + (0,))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path, node


def case_config(base, path, value):
    """A config holding only the section of `path`, with `value` at `path` (lists are copied
    whole from the base config, with the one element replaced)."""
    out = {}
    node, base_node = out, base
    for i, key in enumerate(path[:-1]):
        base_node = base_node[key]
        if isinstance(path[i + 1], int):  # the next step is a list index: copy the list
            node[key] = list(base_node)
            node[key][path[i + 1]] = value
            return out
        node = node.setdefault(key, {})
    node[path[-1]] = value
    return out


def scenario_for(path):
    name = str(path[-1]) if not isinstance(path[-1], int) else str(path[-2])
    if "terrain" in path:
        for prefix, scenario in SCENARIO_OF_PREFIX:
            if name.startswith(prefix):
                return scenario
    return "flat"


def key_name(path):
    return ".".join(str(p) for p in path)


def limit_resources():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def finite_series(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        next(f, None)
        for line in f:
            for field in line.strip().split(","):
                try:
                    if not math.isfinite(float(field)):
                        return False
                except ValueError:
                    pass
    return True


def key_names(node):
    """Every mapping key of the config (the names a message may give)."""
    names = set()
    if isinstance(node, dict):
        for key, value in node.items():
            names.add(str(key))
            names |= key_names(value)
    elif isinstance(node, list):
        for value in node:
            names |= key_names(value)
    return names


def run_case(cli, scratch, base, path, value):
    """Returns None when the case passes, else the reason."""
    folder = tempfile.mkdtemp(dir=scratch)
    try:
        with open(os.path.join(folder, "case.yaml"), "w", encoding="utf-8") as f:
            yaml.safe_dump(case_config(base, path, value), f)
        argv = [cli, "run", "--scenario", scenario_for(path), "--gait", "wave", "--learn",
                "--steps", STEPS, "--config", "case.yaml", "--out", "out"]
        try:
            r = subprocess.run(argv, cwd=folder, capture_output=True, text=True, errors="replace",
                               timeout=TIME_LIMIT_S, preexec_fn=limit_resources,
                               stdin=subprocess.DEVNULL, check=False)
        except subprocess.TimeoutExpired:
            return f"still running after {TIME_LIMIT_S} s"
        return judge(r, folder, path, key_names(base))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def judge(r, folder, path, names):
    err = r.stderr.strip().replace("\n", " | ")[:300]
    if r.returncode < 0:
        return f"killed by signal {-r.returncode}: {err}"
    if os.path.exists(os.path.join(folder, "MUJOCO_LOG.TXT")):
        return "wrote MUJOCO_LOG.TXT"
    for leak in LEAKS:
        if leak in r.stderr or leak in r.stdout:
            return f"raw library text ({leak!r}): {err}"
    if r.returncode == 2:
        leaf = str(path[-1]) if not isinstance(path[-1], int) else str(path[-2])
        if leaf in r.stderr:
            return None
        other = [n for n in names if f"{n} = " in r.stderr or f"'{n}'" in r.stderr]
        return None if other else f"exit 2 without naming '{leaf}' or another key: {err}"
    summary = os.path.join(folder, "out", "summary.json")
    if r.returncode not in (0, 1):
        return f"exit {r.returncode}: {err}"
    if not os.path.exists(summary):
        return f"exit {r.returncode} without a summary: {err}"
    with open(summary, encoding="utf-8") as f:
        status = yaml.safe_load(f).get("status")
    if status == "ok" and not finite_series(os.path.join(folder, "out", "series.csv")):
        return f"exit {r.returncode}, status ok, NaN/Inf in series.csv"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", help="probe only keys containing this text")
    args = ap.parse_args()
    cli = os.path.abspath(args.cli)
    scratch = tempfile.mkdtemp(prefix="neurohex_config_probe_")
    try:
        base_dir = os.path.join(scratch, "base")
        r = subprocess.run([cli, "run", "--gait", "wave", "--learn", "--steps", "1", "--out",
                            base_dir], capture_output=True, text=True, check=False)
        if r.returncode != 0:
            sys.exit(f"the default run failed: {r.stderr}")
        with open(os.path.join(base_dir, "config.yaml"), encoding="utf-8") as f:
            base = yaml.safe_load(f)
        cases = []
        for path, default in numeric_leaves(base):
            if args.only and args.only not in key_name(path):
                continue
            values = INT_VALUES if isinstance(default, int) else FLOAT_VALUES
            cases += [(path, v) for v in values]
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results = list(pool.map(lambda c: run_case(cli, scratch, base, *c), cases))
        failures = [(key_name(p), v, why) for (p, v), why in zip(cases, results) if why]
        keys = len({key_name(p) for p, _ in cases})
        print(f"{len(cases)} runs over {keys} numeric keys, {len(failures)} failed")
        for key, value, why in failures:
            print(f"FAIL {key} = {value!r}: {why}")
        return 1 if failures else 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
