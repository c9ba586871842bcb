#!/bin/sh
# Every proof of a suite version through the standalone checker (docs/suite.md): for each case of
# VERSION_DIR/manifest, `exactgrasp-check --complete` must accept NAME.triples.proof with the list
# NAME.triples, and `--pairs` NAME.pairs.proof with NAME.pairs, and name the case's contact text
# (its sha256) in the verdict. Prints the count; exit 1 at the first proof refused. STEP (default
# 1) checks every STEP-th case only (the sanitizer build: 10).
# usage: check_proofs.sh EXACTGRASP_CHECK VERSION_DIR [STEP]
set -eu
checker=$1
dir=$2
step=${3:-1}
n=0
for name in $(tail -n +2 "$dir/manifest" | cut -d' ' -f1 | awk -v s="$step" '(NR - 1) % s == 0'); do
  base=$dir/cases/$name
  sum=$(sha256sum "$base.txt" | cut -d' ' -f1)
  for arity in triples pairs; do
    out=$("$checker" --complete "--$arity" "$base.txt" "$base.$arity.proof" "$base.$arity" 2>&1) || {
      echo "refused: $name ($arity): $out"
      exit 1
    }
    case $out in
      *"complete: the grasp list is exactly the FC set (about $arity of "*"sha256 $sum)"*) ;;
      *) echo "unexpected verdict: $name ($arity): $out"; exit 1 ;;
    esac
  done
  n=$((n + 1))
done
[ "$n" -ge 1 ] || { echo "no case in $dir/manifest"; exit 1; }
echo "$n cases: every triple and pair proof accepted by exactgrasp-check"
