#!/usr/bin/env bash
# Fails when an include runs against the module order (README, "How a figure is rendered"):
#   geometry <- scene <- figure -> draw <- render <- vector <- cli   (golden needs
#   no GL; base is under all; figure, the scene -> DrawList adapter, alone sees
#   both; vector draws a DrawList through render's depth), when an include
#   climbs out of its module's root with "../" (which would slip past both the
#   grep and the build's include roots), and when the geometry core does I/O.
# The build enforces the same order
# (cmake/modules.cmake: a target sees only the headers of what it links);
# this grep is the second net, and it reads the sources without building.
set -u
src=${1:?usage: module_order.sh SRC_DIR}
status=0
forbid() { # module, pattern of modules it must not include
  [ -d "$src/$1" ] || return 0
  hits=$(grep -rnE "#include [\"<]($2)/" "$src/$1" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "module order: $1 must not include $2:"; echo "$hits"; status=1
  fi
}
forbid base 'geometry|scene|draw|render|golden|cli|typeset|figure|vector'
forbid geometry 'scene|draw|render|golden|cli|typeset|vector'
forbid scene 'figure|draw|render|golden|cli|vector'
forbid typeset 'scene|figure|draw|render|golden|cli|vector'
forbid figure 'render|golden|cli|vector'
forbid draw 'scene|typeset|figure|render|golden|cli|vector'
forbid render 'scene|typeset|figure|geometry|golden|cli|vector'
forbid golden 'scene|figure|draw|render|cli|vector'
forbid vector 'scene|typeset|figure|geometry|golden|cli'
relative=$(grep -rnE '#include "\.\.?/' "$src" 2>/dev/null)
if [ -n "$relative" ]; then
  echo "module order: an include by a relative path (name the module: \"draw/x.h\"):"; echo "$relative"; status=1
fi
io=$(grep -rnE '#include <(iostream|fstream|cstdio|stdio\.h)>' "$src/geometry" 2>/dev/null)
if [ -n "$io" ]; then echo "geometry does I/O:"; echo "$io"; status=1; fi
[ $status -eq 0 ] && echo "module order: ok"
exit $status
