#!/bin/bash
# One shard of a neurohex sweep per Slurm array task. Submit with, e.g.:
#   SWEEP_SPEC=$PWD/sweeps/gap_width.yaml SWEEP_OUT=$PWD/out/gap_width \
#     sbatch --array=0-3 scripts/slurm/sweep.sbatch
# then join the shards:  neurohex sweep merge "$SWEEP_OUT"/shard-* --out "$SWEEP_OUT"
# The binary: $NEUROHEX when set, else `neurohex` on PATH (after `cmake --install build`), else
# build/apps/neurohex/neurohex below the folder the job was submitted from (the source folder
# after scripts/build).
# Each task runs every N-th point starting at its SLURM_ARRAY_TASK_ID, so shards never overlap;
# a task that is killed and resubmitted resumes where it stopped.
#SBATCH --job-name=neurohex-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=neurohex-sweep-%A_%a.out
set -euo pipefail
: "${SWEEP_SPEC:?set SWEEP_SPEC to the sweep file}"
: "${SWEEP_OUT:?set SWEEP_OUT to the output folder}"
if [ -z "${NEUROHEX:-}" ]; then
  if command -v neurohex >/dev/null; then
    NEUROHEX=neurohex
  elif [ -x "${SLURM_SUBMIT_DIR:-$PWD}/build/apps/neurohex/neurohex" ]; then
    NEUROHEX="${SLURM_SUBMIT_DIR:-$PWD}/build/apps/neurohex/neurohex"
  else
    echo "sweep.sbatch: no neurohex binary: set NEUROHEX, install it on PATH (cmake --install" \
      "build), or submit from the source folder after scripts/build" >&2
    exit 2
  fi
fi
K=${SLURM_ARRAY_TASK_ID:?not running as a Slurm array task}
N=${SLURM_ARRAY_TASK_COUNT:?not running as a Slurm array task}
exec "$NEUROHEX" sweep --spec "$SWEEP_SPEC" --out "$SWEEP_OUT/shard-$K" --shard "$K/$N" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
