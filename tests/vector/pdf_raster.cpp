#include "pdf_raster.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace geofig::vector {

std::optional<golden::Pixels> vector_raster(const draw::DrawList& list, render::Renderer& renderer, Format format,
                                            int scale) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("geofig-vector-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const bool pdf = format == Format::pdf;
  const auto v = render_vector_figure(list, renderer, format);
  const fs::path page = dir / (pdf ? "page.pdf" : "page.svg");
  std::ofstream(page, std::ios::binary).write(reinterpret_cast<const char*>(v.bytes.data()), std::streamsize(v.bytes.size()));
  const std::string cmd =
      pdf ? "pdftocairo -png -singlefile -r " + std::to_string(int(list.dpi) * scale) + " -scale-to-x " +
                std::to_string(v.width_px * scale) + " -scale-to-y " + std::to_string(v.height_px * scale) + " " + page.string() + " " + (dir / "page").string() + " 2>/dev/null"
          : "rsvg-convert -w " + std::to_string(v.width_px * scale) + " -h " + std::to_string(v.height_px * scale) + " -o " +
                (dir / "page.png").string() + " " + page.string() + " 2>/dev/null";
  std::optional<golden::Pixels> out;
  if (std::system(cmd.c_str()) == 0) out = golden::read_png(dir / "page.png");
  fs::remove_all(dir);
  return out;
}

std::optional<golden::Pixels> pdf_raster(const draw::DrawList& list, render::Renderer& renderer) {
  return vector_raster(list, renderer, Format::pdf);
}

}  // namespace geofig::vector
