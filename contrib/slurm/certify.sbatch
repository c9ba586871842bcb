#!/usr/bin/env bash
# An array job of complete-proof parts (docs/cluster.md): task K of N writes OUTDIR/part-K.jsonl,
# the part of a complete proof for the grasps whose smallest index is in shard K. Then one job
# joins them (the parts' covers overlap: concatenated they are no proof) and checks the result:
#   job=$(sbatch --parsable --array=0-15 contrib/slurm/certify.sbatch CONTACTS OUTDIR)
#   sbatch --dependency=afterok:$job contrib/slurm/merge.sbatch CONTACTS OUTDIR PROOF
# Options after OUTDIR are certify's (--pairs; --canonical writes part-K.txt instead).
# EXACTGRASP names the binary (default: exactgrasp on PATH). Standalone: sbatch copies it.
#SBATCH --job-name=eg-certify
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=0-(N-1) certify.sbatch CONTACTS OUTDIR [options]" >&2; exit 2; }
if [ "${SLURM_ARRAY_TASK_MIN:-x}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((${SLURM_ARRAY_TASK_COUNT:-0} - 1)) ]; then
  echo "certify.sbatch: submit as an array 0-(N-1), e.g. sbatch --array=0-15" >&2
  exit 2
fi
contacts=$1 out=$2
shift 2
ext=jsonl
for a in "$@"; do [ "$a" = --canonical ] && ext=txt; done
mkdir -p "$out"
exec "${EXACTGRASP:-exactgrasp}" certify --complete --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" "$@" \
  -o "$out/part-$(printf %07d "$SLURM_ARRAY_TASK_ID").$ext" "$contacts"
