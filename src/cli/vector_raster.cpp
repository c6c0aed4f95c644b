#include "cli/vector_raster.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli/install_hint.h"
#include "cli/subprocess.h"

namespace geofig::cli {

const char* rasterizer_of(scene::OutputFormat format) {
  return format == scene::OutputFormat::pdf ? "pdftocairo" : "rsvg-convert";
}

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
  return pixels;
}

}  // namespace geofig::cli
