#!/usr/bin/env bash
# Set up, build, and run the main job on the embedded example: exactgrasp demo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset default >/dev/null
cmake --build build -j"$(nproc)" --target exactgrasp
exec build/exactgrasp demo
