#include "render/dynamic_library.h"

#include <dlfcn.h>

#include "base/process_profile.h"
#include "render/context.h"

namespace geofig::render {

namespace {
// dlopen, timed for GEOFIG_PROFILE: libOSMesa brings LLVM, whose relocations
// are a good part of a one-figure process.
void* open_library(const char* soname) {
  const base::ProfiledPhase phase(std::string("load ") + soname);
  return dlopen(soname, RTLD_NOW | RTLD_LOCAL);
}
}  // namespace

DynamicLibrary::DynamicLibrary(const char* soname) : handle_(open_library(soname)) {
  if (!handle_) {
    const char* why = dlerror();
    throw RenderError(std::string("cannot load ") + soname + ": " + (why ? why : "unknown error"));
  }
}

DynamicLibrary::~DynamicLibrary() {
  // Mesa's drivers do not support being unloaded and reloaded in one process
  // reliably; the library stays mapped until exit, which is what dlclose
  // would leave in practice anyway.
}

void* DynamicLibrary::symbol(const char* name) const {
  void* s = dlsym(handle_, name);
  if (!s) throw RenderError(std::string("missing symbol ") + name);
  return s;
}

}  // namespace geofig::render
