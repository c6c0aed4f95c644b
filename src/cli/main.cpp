// geofig — figures of robotics geometry, headless, into PNG files.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "draw/label_sheet.h"
#include "draw/primitive_sheet.h"
#include "render/huge_pages.h"
#include "render/png.h"
#include "render/renderer.h"

namespace {

constexpr const char* kUsage =
    "usage: geofig <command> [options]\n"
    "\n"
    "commands:\n"
    "  render FILE_OR_DIR... [-o DIR]   render scenes into DIR (default figures/)\n"
    "  sheet [-o FILE] [--backend osmesa|egl] [--labels]\n"
    "                                   render the primitive sheet (every primitive and style),\n"
    "                                   or with --labels the label sheet (every typeset construct)\n"
    "  --help                           this text\n"
    "  --version                        print the version\n"
    "\n"
    "exit status: 0 success, 1 bad input, 2 environment failure (no context, unwritable output)\n";

int render(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> scenes;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o") { ++i; continue; }
    std::filesystem::path p(args[i]);
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".yaml") scenes.push_back(e.path());
      }
    } else if (std::filesystem::exists(p, ec)) {
      scenes.push_back(p);
    } else {
      std::fprintf(stderr, "%s: error: no such file or directory\n", args[i].c_str());
      return 1;
    }
  }
  std::printf("geofig render: found %zu scene(s); the scene language is not built yet, rendered 0 figures\n",
              scenes.size());
  return 0;
}

int sheet(const std::vector<std::string>& args) {
  std::string out = "figures/primitive-sheet.png";
  geofig::render::Backend backend = geofig::render::Backend::osmesa;
  bool labels = false;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--labels") {
      labels = true;
    } else if (args[i] == "-o" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i] == "--backend" && i + 1 < args.size()) {
      const std::string b = args[++i];
      if (b == "osmesa") backend = geofig::render::Backend::osmesa;
      else if (b == "egl") backend = geofig::render::Backend::egl;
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
    geofig::render::Renderer renderer(backend);
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig: warning: %s\n", w.c_str());
    const auto list = labels ? geofig::draw::label_sheet(geofig::typeset::Typesetter()) : geofig::draw::primitive_sheet();
    auto result = renderer.render(list);
    for (const auto& w : result.warnings) std::fprintf(stderr, "geofig: warning: %s\n", w.c_str());
    geofig::render::write_file_atomically(out, geofig::render::encode_png(result.image, list.dpi));
    std::printf("wrote %s (%s, %s)\n", out.c_str(), geofig::render::to_string(backend), renderer.info().renderer.c_str());
  } catch (const std::exception& e) {  // no context, unwritable output, missing fonts
    std::fprintf(stderr, "geofig: error: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  geofig::render::relaunch_with_huge_pages(argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") { std::puts("geofig 0.1.0"); return 0; }
  if (args[0] == "render") return render({args.begin() + 1, args.end()});
  if (args[0] == "sheet") return sheet({args.begin() + 1, args.end()});
  std::fprintf(stderr, "geofig: error: unknown command '%s'\n%s", args[0].c_str(), kUsage);
  return 1;
}
