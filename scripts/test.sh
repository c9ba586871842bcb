#!/usr/bin/env bash
# Set up, build, and run the whole test suite through ctest.
#   scripts/test.sh            Release build in build/
#   scripts/test.sh sanitize   ASan + UBSan build in build-sanitize/
#   scripts/test.sh tsan       ThreadSanitizer build in build-tsan/ (the threaded code's tests)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j"$(nproc)"
ctest --preset "$preset" -j"$(nproc)"
