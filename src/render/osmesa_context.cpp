// The OSMesa back end: Debian 12's libOSMesa (removed from Mesa 25.1, so EGL
// is the path that survives). We render into our own framebuffer objects;
// the OSMesa buffer is a 1x1 placeholder that MakeCurrent requires.
// glcorearb.h (through context.h) first: GL/gl.h, included by osmesa.h,
// would otherwise hide glcorearb's GL 1.x function-pointer types.
#include "render/context.h"
#include "render/dynamic_library.h"

#include <GL/osmesa.h>

#include <array>

namespace geofig::render {

namespace {

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyContext = void (*)(OSMesaContext);
using GetProc = OSMESAproc (*)(const char*);

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(std::vector<std::string> warnings) : lib_(library_of(Backend::osmesa)) {
    auto create = lib_.function<CreateContextAttribs>("OSMesaCreateContextAttribs");
    auto make_current = lib_.function<MakeCurrent>("OSMesaMakeCurrent");
    destroy_ = lib_.function<DestroyContext>("OSMesaDestroyContext");
    auto get_proc = lib_.function<GetProc>("OSMesaGetProcAddress");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = create(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesaCreateContextAttribs failed to create an OpenGL 4.5 core context");
    if (!make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw RenderError("OSMesaMakeCurrent failed");
    }
    std::string missing;
    const auto lookup = [get_proc](const char* name) { return reinterpret_cast<void*>(get_proc(name)); };
    if (!load_gl_api(gl_, lookup, missing)) {
      throw RenderError("OSMesaGetProcAddress has no " + missing);
    }
    info_.backend = Backend::osmesa;
    info_.renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    info_.warnings = std::move(warnings);
  }
  ~OsMesaContext() override {
    if (ctx_) destroy_(ctx_);
  }

 private:
  DynamicLibrary lib_;
  OSMesaContext ctx_ = nullptr;
  DestroyContext destroy_ = nullptr;
  std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::vector<std::string> warnings) {
  return std::make_unique<OsMesaContext>(std::move(warnings));
}

}  // namespace geofig::render
