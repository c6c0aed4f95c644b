#include "render/context.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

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
  // llvmpipe needs the draw module's LLVM path: DRAW_USE_LLVM=false crashes
  // it at the first draw (measured with Mesa 22.3).
  if (const char* draw_llvm = std::getenv("DRAW_USE_LLVM"); draw_llvm && std::strcmp(draw_llvm, "true") != 0) {
    warnings.push_back(std::string("DRAW_USE_LLVM=") + draw_llvm + " is not supported (llvmpipe crashes without it); ignored");
    unsetenv("DRAW_USE_LLVM");
  }
  if (!allow_gpu) setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  return warnings;
}

// The warnings of the environment pinned by start_loading_gl_library, for
// the first context to report.
std::mutex early_mutex;
std::vector<std::string> early_warnings;
}  // namespace

const char* library_of(Backend backend) { return backend == Backend::osmesa ? "libOSMesa.so.8" : "libEGL.so.1"; }

void start_loading_gl_library(Backend backend, bool allow_gpu) {
  // The environment first: setenv beside a thread that reads it (the
  // libraries' initializers) would be a race.
  auto warnings = pin_software_driver(allow_gpu);
  {
    std::lock_guard lock(early_mutex);
    early_warnings.insert(early_warnings.end(), warnings.begin(), warnings.end());
  }
  // Loaded for good (as DynamicLibrary keeps it): the context's own dlopen
  // then finds it, or waits for this one under the loader's lock.
  std::thread([soname = library_of(backend)] { dlopen(soname, RTLD_NOW | RTLD_LOCAL); }).detach();
}

std::unique_ptr<GlContext> create_context(Backend backend, bool allow_gpu) {
  auto warnings = pin_software_driver(allow_gpu);
  {
    std::lock_guard lock(early_mutex);
    warnings.insert(warnings.begin(), early_warnings.begin(), early_warnings.end());
    early_warnings.clear();
  }
  return backend == Backend::osmesa ? create_osmesa_context(std::move(warnings))
                                    : create_egl_context(std::move(warnings), allow_gpu);
}

}  // namespace geofig::render
