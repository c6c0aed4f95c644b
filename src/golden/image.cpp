#include "golden/image.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include <cstdio>

#include "base/digest.h"

namespace geofig::golden {

std::optional<Pixels> read_png(const std::filesystem::path& path, std::string* error) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    if (error) *error = std::string("cannot read ") + path.string() + ": " + stbi_failure_reason();
    return std::nullopt;
  }
  Pixels p;
  p.width = w;
  p.height = h;
  p.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
  stbi_image_free(data);
  return p;
}

bool write_png(const Pixels& p, const std::filesystem::path& path) {
  return stbi_write_png(path.c_str(), p.width, p.height, 4, p.rgba.data(), p.width * 4) != 0;
}

std::string digest(const Pixels& p) {
  return base::Digest().add_le32(uint32_t(p.width)).add_le32(uint32_t(p.height)).add(p.rgba.data(), p.rgba.size()).hex();
}

}  // namespace geofig::golden
