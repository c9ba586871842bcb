#!/usr/bin/env bash
# The live SLURM test (ctest slurm_live; docs/cluster.md): a one-node cluster started here
# (contrib/slurm/cluster.sh), the shipped sbatch scripts submitted to it as real array jobs:
#   1. enumerate shards (triples, then pairs): concatenated, byte-identical to one run;
#   2. complete-proof parts + the merge job: a complete proof both checkers accept, equal to the
#      engine's FC list (JSON lines, and the canonical form through exactgrasp-check);
#   3. a fuzz campaign of 3 shards, one task requeued mid-run (SIGTERM, state saved, resumed):
#      every case counted once, the counts per pair equal to one unsharded run's, one corpus.
# usage: tests/slurm/run.sh EXACTGRASP EXACTGRASP_CHECK
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: tests/slurm/run.sh EXACTGRASP EXACTGRASP_CHECK" >&2; exit 2; }
src=$(cd "$(dirname "$0")/../.." && pwd)
EXACTGRASP=$(realpath "$1") EXACTGRASP_CHECK=$(realpath "$2")
export EXACTGRASP EXACTGRASP_CHECK
slurm="$src/contrib/slurm"
work=$(mktemp -d "${TMPDIR:-/tmp}/exactgrasp-slurm-XXXXXX")
cleanup() {
  "$slurm/cluster.sh" stop "$work/cluster" >/dev/null 2>&1 || true
  [ "${KEEP:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "slurm_live: FAILED: $*" >&2; tail -20 "$work"/log/* 2>/dev/null >&2 || true; exit 1; }
eval "$("$slurm/cluster.sh" start "$work/cluster")"
mkdir -p "$work/log"
# Waits for every task of job $1 to leave the queue (at most $2 seconds), then checks each ended
# COMPLETED (scontrol keeps finished jobs for MinJobAge, 300 s by default).
wait_job() {
  local job=$1 limit=${2:-120} t=0
  while squeue -h -j "$job" 2>/dev/null | grep -q .; do
    sleep 0.5
    t=$((t + 1))
    [ $t -lt $((2 * limit)) ] || fail "job $job still queued after $limit s"
  done
  local bad
  bad=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | grep -v 'JobState=COMPLETED' || true)
  [ -z "$bad" ] || fail "job $job: $bad"
}
cd "$work"
# A degenerate set: 64 contacts on the boundary of a square, axis-aligned normals, mu 1/2 and 1.
/usr/bin/python3 - >c.txt <<'PY'
for k in range(64):
    s, t = k % 4, k // 4
    mu = "1" if k % 3 == 0 else "1/2"
    print([f"{t} 0 0 1", f"16 {t} -1 0", f"{t} 16 0 -1", f"0 {t} 1 0"][s], mu)
PY

# 1. enumerate shards.
"$EXACTGRASP" enumerate c.txt -o one.txt
"$EXACTGRASP" enumerate --pairs c.txt -o one-pairs.txt
j1=$(sbatch --parsable --array=0-4 -o "log/enum-%a.out" "$slurm/enumerate.sbatch" c.txt enum)
j2=$(sbatch --parsable --array=0-2 -o "log/pairs-%a.out" "$slurm/enumerate.sbatch" c.txt pairs --pairs)
wait_job "$j1"
wait_job "$j2"
[ "$(ls enum | wc -l)" = 5 ] || fail "enumerate: $(ls enum | wc -l) parts, not 5"
cat enum/part-*.txt | cmp -s - one.txt || fail "enumerate: the shards' concatenation differs from one run"
cat pairs/part-*.txt | cmp -s - one-pairs.txt || fail "enumerate --pairs: the shards' concatenation differs"
[ -s one.txt ] || fail "enumerate: no FC triple (the test set is wrong)"
# An array that is not 0-(N-1) is refused by the script (a shard would be missing).
j=$(sbatch --parsable --array=1-3 -o "log/bad-%a.out" "$slurm/enumerate.sbatch" c.txt bad)
while squeue -h -j "$j" 2>/dev/null | grep -q .; do sleep 0.5; done
grep -q "submit as an array 0-(N-1)" log/bad-1.out || fail "enumerate.sbatch accepted --array=1-3"
[ ! -e bad ] || fail "enumerate.sbatch wrote output for --array=1-3"
echo "slurm_live: [$SECONDS s] enumerate: 5 shards (triples), 3 (pairs): byte-identical to one run ($(wc -l <one.txt) triples)"

# 2. complete-proof parts and the merge job, JSON lines and canonical.
j=$(sbatch --parsable --array=0-3 -o "log/cert-%a.out" "$slurm/certify.sbatch" c.txt parts)
m=$(sbatch --parsable --dependency=afterok:"$j" -o log/merge.out "$slurm/merge.sbatch" c.txt parts proof.jsonl)
jc=$(sbatch --parsable --array=0-2 -o "log/certc-%a.out" "$slurm/certify.sbatch" c.txt cparts --canonical)
mc=$(sbatch --parsable --dependency=afterok:"$jc" -o log/mergec.out "$slurm/merge.sbatch" c.txt cparts proof.txt)
wait_job "$m" 180
wait_job "$mc" 180
grep -q "^complete (about triples of 64 contacts" log/merge.out || fail "merge.sbatch: $(tail -1 log/merge.out)"
grep -q "^complete (about triples of 64 contacts" log/mergec.out || fail "merge.sbatch (canonical): $(tail -1 log/mergec.out)"
"$EXACTGRASP" check --complete c.txt proof.jsonl one.txt | grep -q "^complete: the grasp list is exactly the FC set" ||
  fail "check --complete: the merged proof is not the FC list's"
"$EXACTGRASP_CHECK" --complete proof.txt.contacts proof.txt one.txt | grep -q "^complete: the grasp list is exactly" ||
  fail "exactgrasp-check: the merged canonical proof"
# Concatenated instead of merged, the parts are no proof: the merge is what makes one.
if cat parts/part-*.jsonl | "$EXACTGRASP" check --complete c.txt /dev/stdin >/dev/null; then
  echo "slurm_live: note: this set's parts happen to concatenate to a proof"
fi
echo "slurm_live: [$SECONDS s] certify: 4 parts + merge job and 3 canonical parts + merge job: complete, both checkers"

# 3. a fuzz campaign, one task requeued mid-run.
# Enough cases that a shard runs for seconds even on a fast idle machine (about 8,000 cases/s a
# core here): the task must be caught after its first state save (1 s) and before its end.
runs=90000
"$EXACTGRASP" fuzz --runs $runs --seed 5 --engines exact:brute,fast:exact --no-shrink --quiet >one-fuzz.txt || true
jf=$(sbatch --parsable --array=0-2 -o "log/fuzz-%a.out" "$slurm/fuzz.sbatch" fz $runs --seed 5 --engines exact:brute,fast:exact --no-shrink)
# Requeue task 1 once it has saved a state (it saves every second) and before it is done.
t=0
until compgen -G "fz/corpus-1/state-*" >/dev/null; do
  sleep 0.2
  t=$((t + 1))
  [ $t -lt 600 ] || fail "fuzz task 1 never saved a state"
done
[ ! -e fz/summary-1.txt ] || fail "fuzz task 1 finished before it could be requeued (make runs larger)"
scontrol requeue "${jf}_1"
# SLURM holds a requeued job about two minutes before it is eligible again (as on any cluster);
# the test lets it start as soon as it is pending.
t=0
until scontrol -o show job "${jf}_1" | grep -q "JobState=PENDING"; do
  sleep 0.2
  t=$((t + 1))
  [ $t -lt 300 ] || fail "fuzz task 1 not pending after the requeue: $(scontrol -o show job "${jf}_1")"
done
scontrol update JobId="${jf}_1" StartTime=now
wait_job "$jf" 300
grep -q "starts (restart 1)" log/fuzz-1.out || fail "fuzz task 1 was not requeued: $(cat log/fuzz-1.out)"
# Resumed, not restarted: its last run did fewer than the shard's cases.
read -r total this < <(sed -n 's/^cases \([0-9]*\) (this run \([0-9]*\) .*/\1 \2/p' fz/summary-1.txt)
[ "$total" = $((runs / 3)) ] && [ "$this" -lt "$total" ] || fail "fuzz task 1: cases $total, this run $this: not resumed"
"$slurm/merge_corpora.sh" fz 3 >merged.txt || fail "merge_corpora: $(cat merged.txt)"
grep -q "^cases $runs\$" merged.txt || fail "fuzz: $(grep ^cases merged.txt) counted, not $runs"
for p in exact:brute fast:exact; do
  want=$(sed -n "s/^pair $p .*differ \([0-9]*\) of .*/\1/p" one-fuzz.txt)
  got=$(sed -n "s/^pair $p differ \([0-9]*\)\$/\1/p" merged.txt)
  [ -n "$want" ] && [ "$want" = "$got" ] || fail "fuzz: pair $p differs in $got case(s) over the shards, $want in one run"
done
[ "$(sed -n 's/^pair exact:brute differ //p' merged.txt)" = 0 ] || fail "fuzz: exact:brute differed"
echo "slurm_live: [$SECONDS s] fuzz: 3 shards, task 1 requeued and resumed ($this of its $total cases after the restart): $runs cases counted once; $(head -1 merged.txt)"
echo "slurm_live: passed in $SECONDS s"
