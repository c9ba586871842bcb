#!/bin/sh
# build.sh LIBMOVE3D_CHECKOUT [BUILD_DIR]: builds move3d_fc, the adapter of Move3D's planar
# gpForce_closure_2D_grasp (README.md), from the user's checkout of jmainpri/libmove3d at the
# pinned commit. The function is taken out of graspPlanning/gp_force_closure.c as it is (the rest
# of that file needs the whole of Move3D) into BUILD_DIR and compiled with GLPK (Debian:
# libglpk-dev). The result: BUILD_DIR/move3d_fc (default: build/ here).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 1 ] || { echo "usage: build.sh LIBMOVE3D_CHECKOUT [BUILD_DIR]" >&2; exit 2; }
file="$1/graspPlanning/gp_force_closure.c"
out=${2:-$here/build}
[ -f "$file" ] || { echo "build.sh: $file: no such file (not a libmove3d checkout)" >&2; exit 2; }
[ -f /usr/include/glpk.h ] || { echo "build.sh: /usr/include/glpk.h missing: apt-get install libglpk-dev" >&2; exit 2; }
mkdir -p "$out"
{
  printf '#include <math.h>\n#include <stdio.h>\n#include <stdlib.h>\n#include <glpk.h>\n#line 1 "%s"\n' "$file"
  awk '/^double gpForce_closure_2D_grasp\(/ { on = 1 } on { print } on && /^}/ { exit }' "$file"
} > "$out/gp_force_closure_2d.c"
grep -q '^}' "$out/gp_force_closure_2d.c" || { echo "build.sh: $file: no function gpForce_closure_2D_grasp (another commit than the pinned one?)" >&2; exit 2; }
${CC:-cc} -O2 -w -I"$here/../common" "$here/move3d_fc.c" "$out/gp_force_closure_2d.c" -lglpk -lm -o "$out/move3d_fc"
echo "built $out/move3d_fc (libmove3d $(git -C "$1" rev-parse HEAD 2>/dev/null || echo '(not a git checkout)'))"
