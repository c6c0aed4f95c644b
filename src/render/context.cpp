#include "render/context.h"

#include <cstdlib>
#include <cstring>

namespace geofig::render {

const char* to_string(Backend b) { return b == Backend::osmesa ? "osmesa" : "egl"; }

namespace {
std::vector<std::string> pin_software_driver(bool allow_gpu) {
  std::vector<std::string> warnings;
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver && std::strcmp(driver, "llvmpipe") != 0) {
    warnings.push_back(std::string("GALLIUM_DRIVER=") + driver +
                       " is not supported (it crashes or lacks OpenGL 4.5); using llvmpipe");
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  }
  if (!allow_gpu) setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  return warnings;
}
}  // namespace

std::unique_ptr<GlContext> create_context(Backend backend, bool allow_gpu) {
  auto warnings = pin_software_driver(allow_gpu);
  return backend == Backend::osmesa ? create_osmesa_context(std::move(warnings))
                                    : create_egl_context(std::move(warnings), allow_gpu);
}

}  // namespace geofig::render
