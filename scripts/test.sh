#!/usr/bin/env bash
# Set up, build, and run the whole test suite through ctest.
#   scripts/test.sh            Release build in build/
#   scripts/test.sh sanitize   ASan + UBSan build in build-sanitize/
#   scripts/test.sh tsan       ThreadSanitizer build in build-tsan/ (the threaded code's tests)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
scripts/setup.sh
# ccache (installed by setup.sh) makes a rebuild of an unchanged file free; base_dir keeps its
# keys independent of where the checkout is.
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CMAKE_C_COMPILER_LAUNCHER="${CMAKE_C_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
fi
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j"$(nproc)"
ctest --preset "$preset" -j"$(nproc)"
