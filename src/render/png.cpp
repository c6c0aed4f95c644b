#include "render/png.h"

#include <libdeflate.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "render/context.h"

namespace {
// stb_image_write's zlib hook (STBIW_ZLIB_COMPRESS): libdeflate at level 6,
// which on these machines is about 4x faster than stb's own deflate and
// makes smaller files (PLATFORM.md).
unsigned char* geofig_zlib_compress(unsigned char* data, int data_len, int* out_len, int /*quality*/) {
  libdeflate_compressor* c = libdeflate_alloc_compressor(6);
  if (!c) return nullptr;
  const size_t bound = libdeflate_zlib_compress_bound(c, size_t(data_len));
  auto* out = static_cast<unsigned char*>(std::malloc(bound));
  const size_t n = out ? libdeflate_zlib_compress(c, data, size_t(data_len), out, bound) : 0;
  libdeflate_free_compressor(c);
  if (n == 0) {
    std::free(out);
    return nullptr;
  }
  *out_len = int(n);
  return out;
}
}  // namespace

#define STBIW_ZLIB_COMPRESS geofig_zlib_compress
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace geofig::render {

namespace {

void put_u32(std::vector<uint8_t>& v, uint32_t x) {
  v.push_back(uint8_t(x >> 24));
  v.push_back(uint8_t(x >> 16));
  v.push_back(uint8_t(x >> 8));
  v.push_back(uint8_t(x));
}

std::vector<uint8_t> chunk(const char type[4], const std::vector<uint8_t>& data) {
  std::vector<uint8_t> c;
  put_u32(c, uint32_t(data.size()));
  c.insert(c.end(), type, type + 4);
  c.insert(c.end(), data.begin(), data.end());
  put_u32(c, libdeflate_crc32(0, c.data() + 4, c.size() - 4));
  return c;
}

uint32_t get_u32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

}  // namespace

std::vector<uint8_t> encode_png(const Image& image, double dpi, const PngText& text) {
  // The "Up" filter alone: as small as stb's per-row choice on figures and
  // much faster (PLATFORM.md). stb reads this setting; we always set the same.
  stbi_write_force_png_filter = 2;
  int len = 0;
  unsigned char* png = stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width, image.height, 4, &len);
  if (!png) throw RenderError("PNG encoding failed");
  std::vector<uint8_t> bytes(png, png + len);
  std::free(png);
  // Insert pHYs (and tEXt) after the IHDR chunk: 8 bytes of signature + 25 of IHDR.
  std::vector<uint8_t> extra;
  std::vector<uint8_t> phys;
  const uint32_t ppm = uint32_t(std::lround(dpi / 0.0254));
  put_u32(phys, ppm);
  put_u32(phys, ppm);
  phys.push_back(1);  // unit: metre
  const auto p = chunk("pHYs", phys);
  extra.insert(extra.end(), p.begin(), p.end());
  for (const auto& [key, value] : text) {
    std::vector<uint8_t> t(key.begin(), key.end());
    t.push_back(0);
    t.insert(t.end(), value.begin(), value.end());
    const auto c = chunk("tEXt", t);
    extra.insert(extra.end(), c.begin(), c.end());
  }
  bytes.insert(bytes.begin() + 33, extra.begin(), extra.end());
  return bytes;
}

void write_file_atomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw RenderError("cannot write " + tmp.string() + ": " + std::strerror(errno));
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      std::remove(tmp.c_str());
      throw RenderError("cannot write " + tmp.string() + ": " + std::strerror(errno));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RenderError("cannot write " + path.string() + ": " + ec.message());
  }
}

PngText read_png_text(const std::filesystem::path& path) {
  PngText out;
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> head(8);
  if (!in.read(reinterpret_cast<char*>(head.data()), 8) || head[1] != 'P' || head[2] != 'N' || head[3] != 'G') return out;
  uint8_t hdr[8];
  while (in.read(reinterpret_cast<char*>(hdr), 8)) {
    const uint32_t n = get_u32(hdr);
    const std::string type(reinterpret_cast<char*>(hdr + 4), 4);
    if (type == "IDAT" || type == "IEND") break;
    std::vector<char> data(n + 4);
    if (!in.read(data.data(), std::streamsize(n + 4))) break;
    if (type == "tEXt") {
      const std::string s(data.data(), n);
      const auto z = s.find('\0');
      if (z != std::string::npos) out[s.substr(0, z)] = s.substr(z + 1);
    }
  }
  return out;
}

}  // namespace geofig::render
