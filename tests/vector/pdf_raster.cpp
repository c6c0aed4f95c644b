#include "pdf_raster.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "vector/vector_figure.h"

namespace geofig::vector {

std::optional<golden::Pixels> pdf_raster(const draw::DrawList& list, render::Renderer& renderer) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("geofig-vector-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto v = render_vector_figure(list, renderer, Format::pdf);
  std::ofstream(dir / "page.pdf", std::ios::binary).write(reinterpret_cast<const char*>(v.bytes.data()), std::streamsize(v.bytes.size()));
  const std::string cmd = "pdftocairo -png -singlefile -r " + std::to_string(int(list.dpi)) + " -scale-to-x " +
                          std::to_string(v.width_px) + " -scale-to-y " + std::to_string(v.height_px) + " " +
                          (dir / "page.pdf").string() + " " + (dir / "page").string() + " 2>/dev/null";
  std::optional<golden::Pixels> out;
  if (std::system(cmd.c_str()) == 0) out = golden::read_png(dir / "page.png");
  fs::remove_all(dir);
  return out;
}

}  // namespace geofig::vector
