// PNG out: stb_image_write with libdeflate as its deflate, the dpi in a pHYs
// chunk (so LaTeX's \includegraphics sizes the figure right) and no time
// stamps, so the same image gives the same bytes. Files are written
// atomically: a temporary file in the same folder, then a rename.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "render/image.h"

namespace geofig::render {

// Text chunks (tEXt) to record, e.g. {"geofig-scene-hash", "…"}; sorted by key.
using PngText = std::map<std::string, std::string>;

std::vector<uint8_t> encode_png(const Image& image, double dpi, const PngText& text = {});

// Writes bytes to path atomically; throws RenderError when it cannot.
void write_file_atomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

// Reads the tEXt chunks of a PNG file (empty when it is not one).
PngText read_png_text(const std::filesystem::path& path);

}  // namespace geofig::render
