#!/usr/bin/env bash
# Diffs two exactgrasp binaries' `enumerate` output, byte for byte, over a matrix of engines and
# options (docs/engine.md "Behaviour-preserving changes"): every engine, --case-b rows|wholesale,
# --c-sweep scan|tree|adaptive, --threads 1/2, --shard K/3, --pairs, and the --stats text and
# --stats-json counters (the times, "N.NNN s" and "seconds*" keys, blanked). Exit 0 when every
# run matches, 1 when any differs (each difference named on stderr), 2 on usage.
#
#   scripts/engine_diff.sh [--no-brute] REF_BINARY NEW_BINARY CONTACTS...
#
# --no-brute skips the O(n^3) engines (brute, double-brute): for contact sets of hundreds.
set -u
brute=1
if [ "${1:-}" = "--no-brute" ]; then brute=0; shift; fi
if [ $# -lt 3 ]; then
  echo "usage: scripts/engine_diff.sh [--no-brute] REF_BINARY NEW_BINARY CONTACTS..." >&2
  exit 2
fi
ref=$1 new=$2
shift 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
runs=0 diffs=0

# The option sets, one a line.
matrix() {
  for cb in rows wholesale; do
    for cs in adaptive scan tree; do
      for t in 1 2; do echo "--engine exact --case-b $cb --c-sweep $cs --threads $t"; done
    done
    for t in 1 2; do echo "--engine fast --case-b $cb --threads $t"; done
    echo "--engine fast --case-b $cb --shadow"
  done
  for s in 0 1 2; do
    echo "--engine exact --threads 2 --shard $s/3"
    echo "--engine fast --threads 1 --shard $s/3"
  done
  echo "--engine exact --pairs"
  echo "--engine fast --pairs"
  echo "--engine exact --count --threads 2"
  if [ $brute = 1 ]; then
    echo "--engine brute"
    echo "--engine brute --pairs"
    echo "--engine double-brute"
  fi
}

# Runs one binary: stdout, the normalised --stats text and --stats-json, the exit status.
run() {
  local bin=$1 tag=$2 file=$3
  shift 3
  local stats_json=()
  case " $* " in *" --shadow "*|*" --pairs "*) ;; *) stats_json=(--stats-json "$tmp/$tag.json") ;; esac
  rm -f "$tmp/$tag.json"
  "$bin" enumerate --no-progress --stats "${stats_json[@]}" "$@" "$file" >"$tmp/$tag.out" 2>"$tmp/$tag.err"
  echo "exit $?" >>"$tmp/$tag.out"
  sed -E -i 's/[0-9]+\.[0-9]+ s\b/T s/g' "$tmp/$tag.err"
  if [ -f "$tmp/$tag.json" ]; then
    sed -E 's/"seconds[a-z_]*":[-0-9.e+]+/"seconds":T/g' "$tmp/$tag.json" >>"$tmp/$tag.err"
  fi
}

for file in "$@"; do
  while IFS= read -r opts; do
    # shellcheck disable=SC2086
    run "$ref" ref "$file" $opts
    # shellcheck disable=SC2086
    run "$new" new "$file" $opts
    runs=$((runs + 1))
    if ! cmp -s "$tmp/ref.out" "$tmp/new.out" || ! cmp -s "$tmp/ref.err" "$tmp/new.err"; then
      diffs=$((diffs + 1))
      echo "DIFFERS: $file $opts" >&2
      diff "$tmp/ref.err" "$tmp/new.err" | head -5 >&2
    fi
  done < <(matrix)
done
echo "engine_diff: $runs runs, $diffs differ" >&2
[ $diffs = 0 ]
