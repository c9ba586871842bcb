#!/usr/bin/env bash
# After certify.sbatch's array (--dependency=afterok:JOB): joins OUTDIR/part-* into one complete
# proof PROOF (certify --merge) and checks it (check --complete; a canonical proof is checked by
# exactgrasp-check, with the contacts in canonical form), docs/cluster.md.
#   sbatch --dependency=afterok:$job contrib/slurm/merge.sbatch CONTACTS OUTDIR PROOF [--pairs]
#SBATCH --job-name=eg-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: sbatch merge.sbatch CONTACTS OUTDIR PROOF [--pairs]" >&2; exit 2; }
contacts=$1 out=$2 proof=$3
shift 3
eg=${EXACTGRASP:-exactgrasp}
"$eg" certify --merge "$@" -o "$proof" "$contacts" "$out"/part-*
if [ "$(head -c 2 "$proof")" = "p " ]; then
  "$eg" certify --canonical --contacts-out "$proof.contacts" -o /dev/null "$contacts" /dev/null
  "${EXACTGRASP_CHECK:-exactgrasp-check}" --complete "$@" "$proof.contacts" "$proof"
else
  "$eg" check --complete "$@" "$contacts" "$proof"
fi
