# The module order (README, "How a figure is rendered"), enforced by the build: each module's headers
# are reachable only through its own include root, build/modules/<module>/,
# which holds one link, <module> -> src/<module>. A target sees the headers of
# exactly the modules it links (and their PUBLIC dependencies), so an include
# against the order — `#include "scene/figure.h"` in render, which links draw
# only — fails to compile, not only tests/module_order.sh's grep.
function(geofig_module_headers target module)
  set(root ${CMAKE_BINARY_DIR}/modules/${module})
  if(NOT EXISTS ${root}/${module})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${module} ${root}/${module} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${root})
  elseif(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()
