#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (build-libfuzzer/) and runs each for a bounded time,
# seeded from tests/data and tests/regression (docs/fuzzing.md "libFuzzer harnesses").
#   scripts/libfuzzer.sh [SECONDS]     default 30 s per harness (CI: .ci/run)
# A crash, a sanitizer report, a timeout or a harness's abort() fails the script; the crashing
# input is left as build-libfuzzer/crash-* (or timeout-*, oom-*): turn it into a regression test.
# The corpora build-libfuzzer/corpus-* grow from run to run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
case "$seconds" in '' | *[!0-9]*) echo "usage: scripts/libfuzzer.sh [SECONDS]" >&2; exit 2 ;; esac
scripts/setup.sh
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CMAKE_C_COMPILER_LAUNCHER="${CMAKE_C_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
fi
# -O1 without debug info and without NDEBUG (asserts stay on): the harnesses' clang build is what
# a cold CI run waits for (RelWithDebInfo's -O2 -g made it ~15 of a cold run's 30-40 minutes);
# libFuzzer finds the same inputs at -O1, and a crash is reproduced from its input, not a core.
CC=clang-14 CXX=clang++-14 cmake -S . -B build-libfuzzer -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE=-O1 -DCMAKE_C_FLAGS_RELEASE=-O1 -DEXACTGRASP_BUILD_PYTHON=OFF \
  -DEXACTGRASP_LIBFUZZER=ON >/dev/null
cmake --build build-libfuzzer -j"$(nproc)" --target libfuzzer_readers libfuzzer_engines libfuzzer_proofs
# Seeds: every small file of tests/data and tests/regression as it is (readers, engines), and for
# the proofs harness the same texts behind a 29-byte header (k = 4 contacts: byte 0, then 7 bytes
# per contact), so the certificate and grasp-list readers see them whole.
seeds=build-libfuzzer/seeds
rm -rf "$seeds" "$seeds-proofs" && mkdir -p "$seeds" "$seeds-proofs"
n=0
while IFS= read -r -d '' f; do
  n=$((n + 1))
  cp "$f" "$seeds/$n-$(basename "$f")"
  { printf '\003'; printf 'ABCDEFGHIJKLMNOPQRSTUVWXYZ01'; cat "$f"; } >"$seeds-proofs/$n-$(basename "$f")"
done < <(find tests/data tests/regression -type f -size -64k -print0 | sort -z)
status=0
for h in readers engines proofs; do
  corpus="corpus-$h"
  mkdir -p "build-libfuzzer/$corpus"
  extra=()
  [ "$h" = engines ] && extra=(-max_len=56)
  seed_dir=seeds
  [ "$h" = proofs ] && seed_dir=seeds-proofs
  echo "libfuzzer: $h for $seconds s ($n seed files)"
  # TMPDIR: the proofs harness writes its grasp-list file there.
  if ! (cd build-libfuzzer && TMPDIR="${TMPDIR:-/tmp}" "fuzz/libfuzzer/libfuzzer_$h" -max_total_time="$seconds" \
          -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 "${extra[@]}" "$corpus" "$seed_dir" \
          >"libfuzzer-$h.log" 2>&1); then
    tail -60 "build-libfuzzer/libfuzzer-$h.log"
    echo "libfuzzer: $h FAILED (build-libfuzzer/libfuzzer-$h.log; the input: build-libfuzzer/crash-* or timeout-*)" >&2
    status=1
    continue
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build-libfuzzer/libfuzzer-$h.log")
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' "build-libfuzzer/libfuzzer-$h.log" | tail -1)
  echo "libfuzzer: $h passed: $execs executions, $cov"
done
[ $status -eq 0 ] && echo "libfuzzer: 3 harnesses passed"
exit $status
