#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (build-libfuzzer/) and runs each for a bounded time,
# seeded from tests/data and tests/regression (docs/fuzzing.md "libFuzzer harnesses").
#   scripts/libfuzzer.sh [SECONDS]     default 30 s per harness
# A crash, a sanitizer report or a harness's abort() fails the script; the crashing input is
# left as build-libfuzzer/crash-* (turn it into a regression test).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
scripts/setup.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-libfuzzer -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DEXACTGRASP_LIBFUZZER=ON >/dev/null
cmake --build build-libfuzzer -j"$(nproc)" --target libfuzzer_readers libfuzzer_engines libfuzzer_proofs
seeds=build-libfuzzer/seeds
rm -rf "$seeds" && mkdir -p "$seeds"
find tests/data tests/regression -type f -size -64k -exec cp {} "$seeds"/ \; 2>/dev/null || true
for h in readers engines proofs; do
  corpus="build-libfuzzer/corpus-$h"
  mkdir -p "$corpus"
  extra=()
  [ "$h" = engines ] && extra=(-max_len=56)
  echo "libfuzzer: $h for $seconds s"
  (cd build-libfuzzer && "fuzz/libfuzzer/libfuzzer_$h" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
     -print_final_stats=1 "${extra[@]}" "corpus-$h" seeds 2>"libfuzzer-$h.log") || {
    tail -50 "build-libfuzzer/libfuzzer-$h.log"; echo "libfuzzer: $h FAILED" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "build-libfuzzer/libfuzzer-$h.log" | tail -3
done
echo "libfuzzer: 3 passed, 0 failed"
