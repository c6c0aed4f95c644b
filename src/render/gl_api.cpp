#include "render/gl_api.h"


namespace geofig::render {

bool load_gl_api(GlApi& api, const GetProcAddress& get, std::string& missing) {
#define GEOFIG_GL_LOAD(type, name)                                     \
  api.name = reinterpret_cast<type>(get("gl" #name));                  \
  if (!api.name) {                                                     \
    missing = "gl" #name;                                              \
    return false;                                                      \
  }
  GEOFIG_GL_FUNCTIONS(GEOFIG_GL_LOAD)
#undef GEOFIG_GL_LOAD
  return true;
}

}  // namespace geofig::render
