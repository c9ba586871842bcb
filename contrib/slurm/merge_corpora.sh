#!/usr/bin/env bash
# Joins the corpora and the summaries of a fuzz array job (fuzz.sbatch) in OUTDIR:
#   contrib/slurm/merge_corpora.sh OUTDIR [N]
# OUTDIR/corpus: every case file of OUTDIR/corpus-K, once (a case's file name is its content
# hash, docs/fuzzing.md: the same name is the same case, found by two shards); the resume state
# files stay behind. On stdout: the cases and the differences per pair summed over the shards.
# Exit 1 if a shard has no final summary (still running, or stopped for good): it is named.
set -euo pipefail
[ $# -ge 1 ] && [ $# -le 2 ] || { echo "usage: merge_corpora.sh OUTDIR [N]" >&2; exit 2; }
out=$1
n=${2:-$(find "$out" -maxdepth 1 -name 'corpus-*' -type d | wc -l)}
mkdir -p "$out/corpus"
missing=0 added=0 duplicates=0
for ((k = 0; k < n; ++k)); do
  [ -f "$out/summary-$k.txt" ] || { echo "merge_corpora: shard $k/$n has no summary (not finished)" >&2; missing=1; }
  [ -d "$out/corpus-$k" ] || continue
  while IFS= read -r -d '' f; do
    b=$(basename "$f")
    if [ -e "$out/corpus/$b" ]; then
      cmp -s "$f" "$out/corpus/$b" || { echo "merge_corpora: $b differs between shards" >&2; exit 1; }
      duplicates=$((duplicates + 1))
    else
      cp "$f" "$out/corpus/$b.tmp" && mv "$out/corpus/$b.tmp" "$out/corpus/$b"
      added=$((added + 1))
    fi
  done < <(find "$out/corpus-$k" -maxdepth 1 -type f ! -name 'state-*' -print0 | sort -z)
done
echo "corpus $out/corpus: $added file(s), $duplicates duplicate(s) left out"
# "cases N (this run ...)" and "pair T:R ...: differ D of N" of every shard, summed.
cat "$out"/summary-*.txt 2>/dev/null | awk '
  /^cases / { cases += $2 }
  /^pair / { name = $2; for (i = 3; i <= NF; ++i) if ($i == "differ") { d[name] += $(i + 1); seen[name] = 1 } }
  END {
    printf "cases %d\n", cases
    for (p in seen) printf "pair %s differ %d\n", p, d[p]
  }'
exit $missing
