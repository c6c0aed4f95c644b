#include "cli/vector_raster.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli/install_hint.h"
#include "cli/subprocess.h"

namespace geofig::cli {

const char* rasterizer_of(scene::OutputFormat format) {
  return format == scene::OutputFormat::pdf ? "pdftocairo" : "rsvg-convert";
}

namespace {
// pdftocairo rounds the page's size in pixels up from the scale it derives
// from -scale-to-x and -scale-to-y, and a page of exactly 751 pixels' worth of
// points (180.24 pt at 300 dpi) can come out 752 rows tall. The row or column
// past the size asked for is the page's edge, a sliver of a pixel of paper;
// it is cut so the raster is compared with the PNG at the PNG's size.
void trim_rounded_up_edge(golden::Pixels& p, int width, int height) {
  if (p.width < width || p.height < height || p.width > width + 1 || p.height > height + 1) return;
  if (p.width == width && p.height == height) return;
  std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
  for (int y = 0; y < height; ++y)
    std::copy_n(p.at(0, y), size_t(width) * 4, rgba.begin() + long(size_t(y) * size_t(width) * 4));
  p = golden::Pixels{width, height, std::move(rgba)};
}
}  // namespace

std::optional<golden::Pixels> rasterize_vector(const std::vector<uint8_t>& bytes, scene::OutputFormat format, int width,
                                               int height, std::string& error) {
  const bool pdf = format == scene::OutputFormat::pdf;
  const std::string program = rasterizer_of(format);
  if (!on_path(program)) {
    error = program + " is not installed (" + install_hint(pdf ? "poppler-utils" : "librsvg2-bin") +
            "): it rasterizes the " + scene::format_name(format) + " to compare it";
    return std::nullopt;
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("geofig-raster-" + std::to_string(getpid()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path in = dir / (std::string("figure.") + scene::format_name(format)), out = dir / "figure.png";
  std::ofstream(in, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  const std::string w = std::to_string(width), h = std::to_string(height);
  const std::vector<std::string> argv =
      pdf ? std::vector<std::string>{program, "-png", "-scale-to-x", w, "-scale-to-y", h, "-singlefile", in.string(),
                                     (dir / "figure").string()}
          : std::vector<std::string>{program, "-w", w, "-h", h, "-o", out.string(), in.string()};
  const ChildOutcome run = run_program(argv);
  std::optional<golden::Pixels> pixels;
  if (!run.ok) error = program + " " + run.how;
  else pixels = golden::read_png(out, &error);
  fs::remove_all(dir, ec);
  if (pixels) trim_rounded_up_edge(*pixels, width, height);
  return pixels;
}

}  // namespace geofig::cli
