// A shared library opened at run time (dlopen), closed when destroyed.
#pragma once

#include <string>

namespace geofig::render {

class DynamicLibrary {
 public:
  DynamicLibrary() = default;
  explicit DynamicLibrary(const char* soname);  // throws RenderError with dlerror()'s words
  ~DynamicLibrary();
  DynamicLibrary(DynamicLibrary&& o) noexcept : handle_(o.handle_) { o.handle_ = nullptr; }
  DynamicLibrary& operator=(DynamicLibrary&&) = delete;
  DynamicLibrary(const DynamicLibrary&) = delete;

  // The symbol, or throws RenderError naming it.
  void* symbol(const char* name) const;
  template <class F>
  F function(const char* name) const { return reinterpret_cast<F>(symbol(name)); }

 private:
  void* handle_ = nullptr;
};

}  // namespace geofig::render
