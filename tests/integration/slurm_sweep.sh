#!/usr/bin/env bash
# Integration test: a single-node Slurm cluster on localhost runs a sweep as a job array of the
# shipped scripts/slurm/sweep.sbatch, as docs/sweeps.md shows it (NEUROHEX not set): once from a
# source folder with the binary in build/, once with the binary on PATH. The shards are merged,
# and each merged table must equal a local sweep of the same spec (timing columns aside).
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

# docs/sweeps.md's example as written: submitted from the source folder (its build/ holds the
# binary), NEUROHEX unset and no neurohex on PATH.
CHECKOUT="$WORK/checkout"
mkdir -p "$CHECKOUT/build/apps/neurohex"
ln -s "$SRC/scripts" "$CHECKOUT/scripts"
ln -s "$NEUROHEX" "$CHECKOUT/build/apps/neurohex/neurohex"
(cd "$CHECKOUT" && env -u NEUROHEX PATH=/usr/bin:/bin SWEEP_SPEC="$WORK/sweep.yaml" \
  SWEEP_OUT="$WORK/slurm" sbatch --array=0-3 --wait --output="$WORK/task-%a.out" \
  scripts/slurm/sweep.sbatch) || { cat "$WORK"/task-*.out; exit 1; }
"$NEUROHEX" sweep merge "$WORK"/slurm/shard-* --out "$WORK/slurm"
# Installed: neurohex found on PATH, submitted from anywhere.
mkdir -p "$WORK/bin" "$WORK/elsewhere"
ln -s "$NEUROHEX" "$WORK/bin/neurohex"
(cd "$WORK/elsewhere" && env -u NEUROHEX PATH="$WORK/bin:/usr/bin:/bin" \
  SWEEP_SPEC="$WORK/sweep.yaml" SWEEP_OUT="$WORK/slurm-path" sbatch --array=0-1 --wait \
  --output="$WORK/path-task-%a.out" "$SRC/scripts/slurm/sweep.sbatch") \
  || { cat "$WORK"/path-task-*.out; exit 1; }
"$NEUROHEX" sweep merge "$WORK"/slurm-path/shard-* --out "$WORK/slurm-path"
"$NEUROHEX" sweep --spec "$WORK/sweep.yaml" --out "$WORK/local" --jobs 2

/usr/bin/python3 - "$WORK/local/results.csv" "$WORK/slurm/results.csv" "$WORK/slurm-path/results.csv" <<'PY'
import csv, sys
def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    timing = {"wall_time_s", "realtime_factor", "cpu_time_s", "cpu_realtime_factor"}
    return [{k: v for k, v in r.items() if k not in timing} for r in rows]
local = load(sys.argv[1])
for path in sys.argv[2:]:
    slurm = load(path)
    assert len(slurm) == 8, f"{path}: expected 8 merged rows, got {len(slurm)}"
    assert [r["seed"] for r in slurm] == [str(s) for s in range(1, 9)], f"{path}: rows out of order"
    for a, b in zip(slurm, local):
        diff = {k: (a[k], b.get(k)) for k in a if a[k] != b.get(k)}
        assert not diff, f"{path}: the Slurm sweep differs from the local sweep: {diff}"
print("slurm sweep: 8 points over 4 array tasks (binary from the submit folder's build/) and over"
      " 2 (binary on PATH), NEUROHEX unset; both merged tables equal the local sweep")
PY
