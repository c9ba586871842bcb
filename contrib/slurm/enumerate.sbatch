#!/usr/bin/env bash
# An array job of enumerate shards (docs/cluster.md). Task K of N writes OUTDIR/part-K.EXT (K
# zero-padded to 7 digits); their concatenation in order is byte-identical to one unsharded run:
#   sbatch --array=0-63 contrib/slurm/enumerate.sbatch CONTACTS OUTDIR [enumerate options]
#   cat OUTDIR/part-*.txt > all.txt
# The options are enumerate's (--pairs, --format bin, ...); --threads is the task's CPUs.
# EXACTGRASP names the binary (default: exactgrasp on PATH). Standalone: sbatch copies it.
#SBATCH --job-name=eg-enumerate
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=0-(N-1) enumerate.sbatch CONTACTS OUTDIR [options]" >&2; exit 2; }
# The array must be 0-(N-1) (e.g. --array=0-63 or 0-63%8): every shard K of N, once.
if [ "${SLURM_ARRAY_TASK_MIN:-x}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((${SLURM_ARRAY_TASK_COUNT:-0} - 1)) ]; then
  echo "enumerate.sbatch: submit as an array 0-(N-1), e.g. sbatch --array=0-63" >&2
  exit 2
fi
contacts=$1 out=$2
shift 2
ext=txt
prev=
for a in "$@"; do [ "$prev" = --format ] && ext=$a; prev=$a; done
mkdir -p "$out"
exec "${EXACTGRASP:-exactgrasp}" enumerate --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --no-progress "$@" \
  -o "$out/part-$(printf %07d "$SLURM_ARRAY_TASK_ID").$ext" "$contacts"
