// The EGL back end: Mesa's surfaceless platform (no display, no window),
// llvmpipe unless a GPU is allowed. Rendering goes into our own framebuffer
// objects, so no EGL surface is needed.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <string>
#include <vector>

#include "render/context.h"
#include "render/dynamic_library.h"

namespace geofig::render {

namespace {

// libEGL loads Mesa's DRI driver (dri/swrast_dri.so) itself and unloads it at
// eglTerminate. Mesa's drivers do not support being unloaded and reloaded in
// one process reliably, and an unloaded driver's frames have no name for the
// tools that read stacks (LeakSanitizer's suppressions of Mesa's allocations,
// tests/sanitizers/lsan.supp, match by library name): keep every loaded DRI
// driver mapped until exit, as DynamicLibrary keeps the libraries it opens.
void keep_drivers_loaded() {
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("/dri/") != std::string::npos) static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &drivers);
  for (const auto& d : drivers) dlopen(d.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

using GetProcAddressFn = __eglMustCastToProperFunctionPointerType (*)(const char*);
using GetPlatformDisplay = EGLDisplay (*)(EGLenum, void*, const EGLAttrib*);
using Initialize = EGLBoolean (*)(EGLDisplay, EGLint*, EGLint*);
using BindApi = EGLBoolean (*)(EGLenum);
using ChooseConfig = EGLBoolean (*)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*);
using CreateContext = EGLContext (*)(EGLDisplay, EGLConfig, EGLContext, const EGLint*);
using MakeCurrentFn = EGLBoolean (*)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
using DestroyContextFn = EGLBoolean (*)(EGLDisplay, EGLContext);
using Terminate = EGLBoolean (*)(EGLDisplay);
using GetErrorFn = EGLint (*)();

class EglContext final : public GlContext {
 public:
  EglContext(std::vector<std::string> warnings, bool allow_gpu) : lib_(library_of(Backend::egl)) {
    (void)allow_gpu;  // the driver choice was made through the environment
    auto get_proc = lib_.function<GetProcAddressFn>("eglGetProcAddress");
    auto get_display = lib_.function<GetPlatformDisplay>("eglGetPlatformDisplay");
    auto initialize = lib_.function<Initialize>("eglInitialize");
    auto bind_api = lib_.function<BindApi>("eglBindAPI");
    auto choose = lib_.function<ChooseConfig>("eglChooseConfig");
    auto create = lib_.function<CreateContext>("eglCreateContext");
    make_current_ = lib_.function<MakeCurrentFn>("eglMakeCurrent");
    destroy_ = lib_.function<DestroyContextFn>("eglDestroyContext");
    terminate_ = lib_.function<Terminate>("eglTerminate");
    get_error_ = lib_.function<GetErrorFn>("eglGetError");

    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(surfaceless)");
    EGLint major = 0, minor = 0;
    if (!initialize(display_, &major, &minor)) fail("eglInitialize");
    keep_drivers_loaded();
    if (!bind_api(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!choose(display_, config_attribs, &config, 1, &count) || count == 0) config = EGL_NO_CONFIG_KHR;
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = create(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 4.5 core)");
    if (!make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent(surfaceless)");
    std::string missing;
    const auto lookup = [get_proc](const char* name) { return reinterpret_cast<void*>(get_proc(name)); };
    if (!load_gl_api(gl_, lookup, missing)) throw RenderError("eglGetProcAddress has no " + missing);
    info_.backend = Backend::egl;
    info_.renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    info_.warnings = std::move(warnings);
  }
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) destroy_(display_, context_);
      terminate_(display_);
    }
  }

 private:
  [[noreturn]] void fail(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(get_error_()));
    throw RenderError(std::string(what) + " failed (EGL error " + code + ")");
  }

  DynamicLibrary lib_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  MakeCurrentFn make_current_ = nullptr;
  DestroyContextFn destroy_ = nullptr;
  Terminate terminate_ = nullptr;
  GetErrorFn get_error_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(std::vector<std::string> warnings, bool allow_gpu) {
  return std::make_unique<EglContext>(std::move(warnings), allow_gpu);
}

}  // namespace geofig::render
