#!/usr/bin/env bash
# Regenerates the goldens of tests/test_cli.cpp from a build of exactgrasp:
#   tests/data/golden/regenerate.sh [path/to/exactgrasp]     (default: build/exactgrasp)
# Then REVIEW `git diff tests/data/golden`: a golden is a claim that the output is right. The
# enumerate/certify goldens of box5 and frictionless4 were derived by hand (top of
# tests/test_cli.cpp) and must never change; the others are checked in-process by an independent
# exact test (test_cli "the goldens are what an independent exact test says").
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$(realpath "${1:-$here/../../../build/exactgrasp}")"
cd "$here/../cli"
"$bin" demo --print-example > demo.txt
"$bin" enumerate box5.txt > ../golden/box5.triples
"$bin" enumerate --pairs box5.txt > ../golden/box5.pairs
"$bin" enumerate demo.txt > ../golden/demo.triples
"$bin" enumerate --pairs demo.txt > ../golden/demo.pairs
"$bin" enumerate edges6.txt > ../golden/edges6.triples
"$bin" enumerate --pairs edges6.txt > ../golden/edges6.pairs
"$bin" certify box5.txt > ../golden/box5.certs.jsonl
"$bin" certify --pairs box5.txt > ../golden/box5.pair-certs.jsonl
# Exit status 1 is the expected answer of these three. Of verify's report the golden keeps the
# lines the spec fixes (the summary line, one per difference, the duplicates); the indented
# explanations are checked for their hand-derived facts in tests/test_cli.cpp instead.
skeleton() { grep -E '^(missing|extra|duplicate)'; }
{ "$bin" verify box5.txt box5.theirs || test $? -eq 1; } | skeleton > ../golden/box5.verify-theirs.skeleton
{ "$bin" verify --pairs box5.txt box5.pairs-theirs || test $? -eq 1; } | skeleton > ../golden/box5.verify-pairs-theirs.skeleton
{ "$bin" check box5.txt box5.tampered.jsonl || test $? -eq 1; } | grep -v "^about " > ../golden/box5.check-tampered.out  # the about line: tested in test_proof
echo "regenerated; now review: git diff -- $(realpath --relative-to="$(git rev-parse --show-toplevel)" "$here")"
