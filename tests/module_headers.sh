#!/usr/bin/env bash
# The build enforces the module order (cmake/modules.cmake): with the include
# roots render gets (base, draw, render), a header of draw compiles and a
# header of the scene language does not. Proves the mechanism, not one file.
set -u
cxx=${1:?usage: module_headers.sh CXX BINARY_DIR EIGEN_INCLUDE}; bin=${2:?}; eigen=${3:?}
roots=(-I"$bin/modules/base" -I"$bin/modules/draw" -I"$bin/modules/render" -isystem "$eigen")
probe() { printf '#include "%s"\n' "$1" | "$cxx" -std=c++20 -fsyntax-only "${roots[@]}" -x c++ - 2>/dev/null; }
status=0
probe draw/draw_list.h || { echo "module headers: render cannot see draw, which it links"; status=1; }
probe render/renderer.h || { echo "module headers: render cannot see its own headers"; status=1; }
for h in scene/figure.h figure/figure_drawlist.h typeset/typesetter.h geometry/types.h; do
  probe "$h" && { echo "module headers: render can include $h, which it must not reach"; status=1; }
done
[ $status -eq 0 ] && echo "module headers: render sees base, draw and render only"
exit $status
