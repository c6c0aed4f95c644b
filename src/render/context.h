// The OpenGL context and the back end that made it. One GlContext per
// process is enough: many images share it and reuse its buffers. It is
// owned by the Renderer and destroyed last (nothing global).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_api.h"

namespace geofig::render {

enum class Backend { osmesa, egl };

const char* to_string(Backend b);

// An environment failure (no context, a shader that will not compile, an
// incomplete framebuffer): the message carries the driver's own words.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ContextInfo {
  Backend backend;
  std::string renderer;   // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;    // GL_VERSION
  std::vector<std::string> warnings;  // e.g. an overridden GALLIUM_DRIVER
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlApi& gl() const { return gl_; }
  const ContextInfo& info() const { return info_; }

 protected:
  GlContext() = default;
  GlApi gl_;
  ContextInfo info_{};
};

// Creates a core-profile OpenGL 4.5 context on Mesa's llvmpipe. Before the
// driver loads, a GALLIUM_DRIVER other than llvmpipe is replaced (others
// crash inside context creation or lack GL 4.5) with a warning, and so is a
// DRAW_USE_LLVM that turns off what llvmpipe needs. llvmpipe's
// thread count (LP_NUM_THREADS) is left to the user; pixels do not depend on
// it. With `allow_gpu`, EGL may pick a hardware driver instead.
// Throws RenderError when no context can be made.
std::unique_ptr<GlContext> create_context(Backend backend, bool allow_gpu = false);

// Starts loading the back end's library (libOSMesa brings LLVM: about 60 ms
// of relocations on these machines) on a thread of its own, so that the load
// overlaps what a command does before its first context — the fonts, the
// scene, the DrawList; create_context then finds the library loaded, or waits
// for it. Pins the environment as create_context does first (its warnings
// are the first context's), with the `allow_gpu` the context will have.
void start_loading_gl_library(Backend backend, bool allow_gpu = false);

// The shared library that `backend`'s context is made through.
const char* library_of(Backend backend);

// Implementations, one per back end.
std::unique_ptr<GlContext> create_osmesa_context(std::vector<std::string> warnings);
std::unique_ptr<GlContext> create_egl_context(std::vector<std::string> warnings, bool allow_gpu);

}  // namespace geofig::render
