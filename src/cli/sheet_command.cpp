#include <cstdio>

#include "cli/commands.h"
#include "figure/label_sheet.h"
#include "draw/primitive_sheet.h"
#include "render/png.h"
#include "render/renderer.h"

namespace geofig::cli {

int sheet_command(const Args& args) {
  std::string out = "figures/primitive-sheet.png";
  render::Backend backend = render::Backend::osmesa;
  bool labels = false;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--labels") {
      labels = true;
    } else if (args[i] == "-o" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i] == "--backend" && i + 1 < args.size()) {
      const std::string b = args[++i];
      if (b == "osmesa") backend = render::Backend::osmesa;
      else if (b == "egl") backend = render::Backend::egl;
      else {
        std::fprintf(stderr, "geofig sheet: error: unknown backend '%s' (osmesa or egl)\n", b.c_str());
        return 1;
      }
    } else {
      std::fprintf(stderr, "geofig sheet: error: unknown option '%s'\n", args[i].c_str());
      return 1;
    }
  }
  try {
    render::Renderer renderer(backend);
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig: warning: %s\n", w.c_str());
    const auto list = labels ? figure::label_sheet(typeset::Typesetter()) : draw::primitive_sheet();
    auto result = renderer.render(list);
    for (const auto& w : result.warnings) std::fprintf(stderr, "geofig: warning: %s\n", w.c_str());
    render::write_file_atomically(out, render::encode_png(result.image, list.dpi));
    std::printf("wrote %s (%s, %s)\n", out.c_str(), render::to_string(backend), renderer.info().renderer.c_str());
  } catch (const std::exception& e) {  // no context, unwritable output, missing fonts
    std::fprintf(stderr, "geofig: error: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace geofig::cli
