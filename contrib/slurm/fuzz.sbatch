#!/usr/bin/env bash
# A fuzz campaign as an array job (docs/cluster.md): task K of N runs the cases i = K (mod N) of
# one campaign of RUNS cases, into its own corpus OUTDIR/corpus-K. A task stopped by SLURM
# (scancel, preemption, `scontrol requeue`) gets SIGTERM, saves its state and is requeued; the
# requeued task resumes where it stopped, so every case is run and counted once. Afterwards:
#   sbatch --array=0-31 contrib/slurm/fuzz.sbatch OUTDIR RUNS [fuzz options: --seed, --engines, ...]
#   contrib/slurm/merge_corpora.sh OUTDIR     (one corpus, duplicates removed, the counts summed)
# EXACTGRASP names the binary (default: exactgrasp on PATH). Standalone: sbatch copies it.
#SBATCH --job-name=eg-fuzz
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=0-(N-1) fuzz.sbatch OUTDIR RUNS [fuzz options]" >&2; exit 2; }
if [ "${SLURM_ARRAY_TASK_MIN:-x}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((${SLURM_ARRAY_TASK_COUNT:-0} - 1)) ]; then
  echo "fuzz.sbatch: submit as an array 0-(N-1), e.g. sbatch --array=0-31" >&2
  exit 2
fi
out=$1 runs=$2
shift 2
k=$SLURM_ARRAY_TASK_ID
mkdir -p "$out"
echo "fuzz.sbatch: shard $k/$SLURM_ARRAY_TASK_COUNT starts (restart ${SLURM_RESTART_COUNT:-0})" >&2
# The summary of the run that finished the shard, for merge_corpora.sh (a stopped run's is not).
status=0
"${EXACTGRASP:-exactgrasp}" fuzz --runs "$runs" --shard "$k/$SLURM_ARRAY_TASK_COUNT" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --quiet "$@" --out "$out/corpus-$k" >"$out/summary-$k.partial" || status=$?
case $status in
  0 | 1) mv "$out/summary-$k.partial" "$out/summary-$k.txt" ;;  # done (1: a must-never-differ pair differed)
esac
exit $status
