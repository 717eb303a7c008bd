#!/usr/bin/env bash
# Integration test: a single-node Slurm cluster on localhost runs a sweep as a 4-task job array
# (the shipped scripts/slurm/sweep.sbatch), the shards are merged, and the merged table must
# equal a local sweep of the same spec (timing columns aside).
# Usage: slurm_sweep.sh NEUROHEX_BINARY SOURCE_DIR
set -euo pipefail
NEUROHEX=$(readlink -f "$1")
SRC=$(readlink -f "$2")
for tool in slurmctld slurmd munged sbatch; do
  if ! command -v "$tool" >/dev/null && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIPPED: $tool is not installed (scripts/setup installs it)"
    exit 77
  fi
done
source "$SRC/tests/integration/slurm_cluster.sh"
WORK=$(mktemp -d /tmp/neurohex-slurm-sweep.XXXXXX)
cleanup() { slurm_stop; rm -rf "$WORK"; }
slurm_start
trap cleanup EXIT

cat >"$WORK/sweep.yaml" <<'SPEC'
scenario: flat
gait: tripod
steps: 54
args: [--no-adaptation]
seeds: {from: 1, count: 8}
SPEC

export SWEEP_SPEC="$WORK/sweep.yaml" SWEEP_OUT="$WORK/slurm" NEUROHEX
sbatch --array=0-3 --wait --output="$WORK/task-%a.out" "$SRC/scripts/slurm/sweep.sbatch" \
  || { cat "$WORK"/task-*.out; exit 1; }
"$NEUROHEX" sweep merge "$WORK"/slurm/shard-* --out "$WORK/slurm"
"$NEUROHEX" sweep --spec "$WORK/sweep.yaml" --out "$WORK/local" --jobs 2

/usr/bin/python3 - "$WORK/slurm/results.csv" "$WORK/local/results.csv" <<'PY'
import csv, sys
def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    timing = {"wall_time_s", "realtime_factor", "cpu_time_s", "cpu_realtime_factor"}
    return [{k: v for k, v in r.items() if k not in timing} for r in rows]
slurm, local = load(sys.argv[1]), load(sys.argv[2])
assert len(slurm) == 8, f"expected 8 merged rows, got {len(slurm)}"
assert [r["seed"] for r in slurm] == [str(s) for s in range(1, 9)], "rows out of order"
for a, b in zip(slurm, local):
    diff = {k: (a[k], b.get(k)) for k in a if a[k] != b.get(k)}
    assert not diff, f"the Slurm sweep differs from the local sweep: {diff}"
print("slurm sweep: 8 points over 4 array tasks, merged table equals the local sweep")
PY
