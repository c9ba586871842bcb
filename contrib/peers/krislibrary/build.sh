#!/bin/sh
# build.sh KRISLIBRARY_CHECKOUT [BUILD_DIR]: builds klampt_fc, the adapter of KrisLibrary's planar
# TestForceClosure (README.md), from the user's checkout of krishauser/KrisLibrary at the pinned
# commit. Compiles only the 38 files the test links against (not the whole library and its
# optional dependencies), with KrisLibrary's own Release flags and GLPK (Debian: libglpk-dev).
# JOBS (default 2) compilers run at once. The result: BUILD_DIR/klampt_fc (default: build/ here).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 1 ] || { echo "usage: build.sh KRISLIBRARY_CHECKOUT [BUILD_DIR]" >&2; exit 2; }
src=$(cd "$1" && pwd)
out=${2:-$here/build}
[ -f "$src/robotics/Stability.cpp" ] || { echo "build.sh: $src/robotics/Stability.cpp: no such file (not a KrisLibrary checkout)" >&2; exit 2; }
[ -f /usr/include/glpk.h ] || { echo "build.sh: /usr/include/glpk.h missing: apt-get install libglpk-dev" >&2; exit 2; }
mkdir -p "$out/obj" "$out/include"
ln -sfn "$src" "$out/include/KrisLibrary"   # the sources include <KrisLibrary/...>
flags="-O3 -funroll-loops -DNDEBUG -std=c++17 -fPIC -w -DHAVE_GLPK=1 -DHAS_STD_CMATH=1 -I$src -I$out/include"
files="File Logger geometry/ConvexHull2D geometry/PolytopeProjection geometry/UnboundedPolytope2D math3d/AABB2D
math3d/Line2D math3d/LinearlyDependent math3d/LocalCoordinates2D math3d/LocalCoordinates3D math3d/Plane3D
math3d/Polygon2D math3d/Segment2D math3d/Triangle2D math3d/clip math3d/geometry2d math3d/primitives math/ASCIIShade
math/DiagonalMatrix math/Householder math/MatrixPrinter math/MatrixTemplate math/QRDecomposition math/SVDecomposition
math/SparseMatrixTemplate math/SparseVectorTemplate math/VectorTemplate math/backsubstitute math/complex math/infnan
math/misc optimization/GLPKInterface optimization/LPRobust optimization/LinearProgram utils/SignalHandler
utils/socketutils utils/stringutils robotics/Stability robotics/Contact"
export src out flags
echo "$files" | tr ' ' '\n' | grep . | xargs -P "${JOBS:-2}" -I{} sh -c \
  'o="$out/obj/$(echo {} | tr / _).o"; [ "$o" -nt "$src/{}.cpp" ] || ${CXX:-c++} $flags -c "$src/{}.cpp" -o "$o"'
${CXX:-c++} $flags -I"$here/../common" "$here/klampt_fc.cpp" "$out"/obj/*.o -lglpk -o "$out/klampt_fc"
echo "built $out/klampt_fc (KrisLibrary $(git -C "$src" rev-parse HEAD 2>/dev/null || echo '(not a git checkout)'))"
