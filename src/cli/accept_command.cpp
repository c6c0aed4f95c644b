#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "cli/commands.h"
#include "cli/golden_locations.h"
#include "cli/options.h"
#include "golden/image.h"
#include "golden/manifest.h"

namespace geofig::cli {

namespace {
constexpr const char* kHelp =
    "usage: geofig accept NAME... --golden DIR [--report DIR] --reason \"why it is right\"\n"
    "\n"
    "The only way a golden changes: takes NAME's candidate from the report of the last check\n"
    "(default check-report/), writes DIR/NAME.png and DIR/NAME.ids.png, and records its digest,\n"
    "the environment that rendered it (renderer, Mesa, CPU) and the reason in DIR/NAME.digests;\n"
    "digests accepted before in the same environment stay there as comments, no longer approved.\n"
    "Look at the candidate first. CI never accepts (it refuses when CI is set).\n";
}

int accept_command(const Args& args) {
  std::vector<OptionSpec> specs = GoldenLocations::specs();
  specs.push_back({"--reason", "", "WHY"});
  Options given;
  if (const auto r = parse_options("accept", specs, args, kHelp, given); r != ParseResult::ok) return exit_status(r);
  GoldenLocations at;
  at.read(given);
  const std::string reason = given.value("--reason").value_or("");
  const std::vector<std::string>& names = given.operands;
  if (const char* ci = std::getenv("CI"); ci && *ci && std::string(ci) != "false") {
    std::fprintf(stderr, "geofig accept: error: CI never accepts a golden; accept on a workstation after looking at it\n");
    return 1;
  }
  if (names.empty() || at.golden_dir.empty() || reason.find_first_not_of(" \t") == std::string::npos) {
    std::fprintf(stderr, "geofig accept: error: name the goldens, --golden DIR and --reason (why the candidate is right)\n");
    return 1;
  }
  std::string env = "unknown environment";
  if (std::ifstream e(at.environment_file()); e) std::getline(e, env);
  std::filesystem::create_directories(at.golden_dir);
  for (const auto& n : names) {
    const auto candidate = at.report_dir / n / "actual.png";
    std::string error;
    const auto px = golden::read_png(candidate, &error);
    if (!px) {
      std::fprintf(stderr, "geofig accept: error: no candidate for %s (%s); run geofig check first\n", n.c_str(), error.c_str());
      return 1;
    }
    std::error_code ec;
    std::filesystem::copy_file(candidate, at.golden_dir / (n + ".png"), std::filesystem::copy_options::overwrite_existing, ec);
    for (const auto& [from, to] : {std::pair{"ids.png", ".ids.png"}, std::pair{"names.txt", ".names.txt"}}) {
      if (!ec && std::filesystem::exists(at.report_dir / n / from)) {
        std::filesystem::copy_file(at.report_dir / n / from, at.golden_dir / (n + to), std::filesystem::copy_options::overwrite_existing, ec);
      }
    }
    if (ec) {
      std::fprintf(stderr, "geofig accept: error: cannot write into %s: %s\n", at.golden_dir.string().c_str(), ec.message().c_str());
      return 2;
    }
    if (!golden::record_approval(at.golden_dir / (n + ".digests"), n, golden::digest(*px), env, reason)) {
      std::fprintf(stderr, "geofig accept: error: cannot write %s.digests in %s\n", n.c_str(), at.golden_dir.string().c_str());
      return 2;
    }
    std::printf("accepted %s (%s)\n", n.c_str(), golden::digest(*px).c_str());
  }
  return 0;
}

}  // namespace geofig::cli
