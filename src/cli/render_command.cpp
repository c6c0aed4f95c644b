#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"
#include "cli/scene_render.h"
#include "cli/whole_numbers.h"
#include "base/limits.h"

namespace geofig::cli {

namespace {
constexpr const char* kHelp =
    "usage: geofig render FILE_OR_DIR... [-o DIR] [--size WxH] [--dpi N] [--backend osmesa|egl]\n"
    "                     [--param NAME=VALUE]...\n"
    "\n"
    "Renders each scene into DIR/<scene stem>.png (default figures/); a directory renders every\n"
    "*.yaml in it, in one process. A scene with bad input is reported as file:line:col: error: …\n"
    "and writes nothing; the others are still rendered. --param fixes a parameter (an animated\n"
    "one too: the frame with that value). Exit 0, 1 (bad input), 2 (environment).\n";
}

bool parse_render_options(const Args& args, RenderOptions& o, std::vector<std::string>& inputs, const char* help) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "geofig: error: %s needs a value\n", a.c_str());
        return nullptr;
      }
      return &args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(help, stdout);
      std::exit(0);
    } else if (a == "-o") {
      auto v = value();
      if (!v) return false;
      o.out_dir = *v;
    } else if (a == "--size") {
      auto v = value();
      if (!v) return false;
      const auto wh = parse_whole_pair(*v, 'x');
      const int64_t side = base::kMaxImageSide;
      if (!wh || wh->first < 1 || wh->second < 1 || wh->first > side || wh->second > side) {
        std::fprintf(stderr, "geofig: error: --size %s is not WxH with both sides 1 to %lld\n", v->c_str(),
                     static_cast<long long>(side));
        return false;
      }
      if (wh->first * wh->second > base::kMaxImagePixels) {
        std::fprintf(stderr, "geofig: error: --size %s is over the limit of %lld pixels (8192x8192)\n", v->c_str(),
                     static_cast<long long>(base::kMaxImagePixels));
        return false;
      }
      o.size = std::pair{int(wh->first), int(wh->second)};
    } else if (a == "--dpi") {
      auto v = value();
      if (!v) return false;
      char* end = nullptr;
      const double d = std::strtod(v->c_str(), &end);
      if (*end || !(d >= base::kMinDpi && d <= base::kMaxDpi)) {
        std::fprintf(stderr, "geofig: error: --dpi %s is not a number from 10 to 4800\n", v->c_str());
        return false;
      }
      o.dpi = d;
    } else if (a == "--param") {
      auto v = value();
      if (!v) return false;
      const auto eq = v->find('=');
      char* end = nullptr;
      const double d = eq == std::string::npos ? 0 : std::strtod(v->c_str() + eq + 1, &end);
      if (eq == std::string::npos || eq == 0 || !end || *end || !std::isfinite(d)) {
        std::fprintf(stderr, "geofig: error: --param %s is not NAME=NUMBER\n", v->c_str());
        return false;
      }
      o.params[v->substr(0, eq)] = d;
    } else if (a == "--backend") {
      auto v = value();
      if (!v) return false;
      if (*v == "osmesa") o.backend = render::Backend::osmesa;
      else if (*v == "egl") o.backend = render::Backend::egl;
      else {
        std::fprintf(stderr, "geofig: error: unknown backend '%s' (osmesa or egl)\n", v->c_str());
        return false;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "geofig: error: unknown option '%s'\n%s", a.c_str(), help);
      return false;
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) {
    std::fputs(help, stderr);
    return false;
  }
  return true;
}

int render_command(const Args& args) {
  RenderOptions o;
  std::vector<std::string> inputs;
  if (!parse_render_options(args, o, inputs, kHelp)) return 1;
  const auto scenes = collect_scenes(inputs);
  if (!scenes) return 1;
  if (scenes->empty()) {
    std::printf("geofig render: no scenes found\n");
    return 0;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: error: cannot create the output directory: %s\n", o.out_dir.string().c_str(),
                 ec.message().c_str());
    return 2;
  }
  try {
    const typeset::Typesetter typesetter;
    render::Renderer renderer(o.backend);
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig: warning: %s\n", w.c_str());
    render::FrameWriter writer;
    int status = 0;
    for (const auto& s : *scenes) {
      switch (render_scene(s, o, renderer, typesetter, writer)) {
        case Outcome::written: break;
        case Outcome::bad_input: status = std::max(status, 1); break;
        case Outcome::environment: status = 2; break;
      }
    }
    writer.finish();
    return status;
  } catch (const std::exception& e) {  // no context, no fonts, unwritable output
    std::fprintf(stderr, "geofig: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace geofig::cli
