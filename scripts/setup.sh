#!/usr/bin/env bash
# Installs the Debian packages exactgrasp needs, if any is missing. Safe to run again.
set -euo pipefail
packages=(cmake ninja-build g++ pkg-config libcgal-dev libgmp-dev libmpfr-dev libboost-dev
          libeigen3-dev doctest-dev nlohmann-json3-dev
          chromium  # the suite opens verify --html's page in it (tests/test_html_report.cpp)
          python3 python3-dev python3-numpy python3-pytest pybind11-dev  # the Python module
          ccache  # scripts/test.sh compiles through it
          clang-14 libclang-rt-14-dev  # scripts/libfuzzer.sh: clang's -fsanitize=fuzzer runtime
          slurm-wlm munge  # the live SLURM test (tests/slurm/run.sh, contrib/slurm/cluster.sh)
          python3-distributed  # Dask: the Python shards test (python/tests, docs/cluster.md)
          libxml2-utils python3-junitparser  # suite run --junit: the schema check and a real reader
          libglpk-dev python3-scipy)  # contrib/peers: the KrisLibrary and Move3D adapters, the course's linprog test
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
