#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/golden_locations.h"
#include "cli/options.h"
#include "cli/vector_raster.h"
#include "golden/image.h"
#include "golden/manifest.h"
#include "golden/objects.h"
#include "golden/report.h"

namespace geofig::cli {

namespace {
constexpr const char* kAcceptHelp =
    "usage: geofig accept NAME... --golden DIR [--report DIR] --reason \"why it is right\"\n"
    "       geofig accept --all --golden DIR [--report DIR] --reason \"why it is right\"\n"
    "\n"
    "The only way a golden changes: takes NAME's candidate from the report of the last check\n"
    "(default check-report/; a ctest run of geofig_add_golden_tests leaves one report folder per\n"
    "test, REPORT/NAME/, found as well), writes DIR/NAME.png, DIR/NAME.ids.png and the object\n"
    "names, and records its digest, the environment that rendered it (renderer, Mesa, CPU) and the\n"
    "reason in DIR/NAME.digests; digests accepted before in the same environment stay there as\n"
    "comments, no longer approved. NAME.pdf or NAME.svg (a vector figure's raster, checked against\n"
    "NAME.png) approves that raster's digest in DIR/NAME.digests, for its rasterizer and environment,\n"
    "and leaves the PNG golden as it is. --all accepts every failed candidate of the report, after\n"
    "listing them. Look at the candidates first. CI never accepts (it refuses when CI is set).\n";

// The report folder that holds NAME's candidate: the report itself, or
// ctest's per-test folder REPORT/NAME/ (geofig_add_golden_tests).
std::optional<std::filesystem::path> candidate_folder(const std::filesystem::path& report, const std::string& name) {
  for (const auto& dir : {report, report / name}) {
    if (std::filesystem::exists(dir / name / "actual.png")) return dir;
  }
  return std::nullopt;
}

// A vector figure's raster is approved by its digest alone, in its PNG's
// manifest: its golden stays the PNG, which every format is compared with. A
// digest, not a larger real-pixel allowance, so what was looked at passes and
// nothing else: an allowance would let any later change of as many pixels
// through. Recorded for the rasterizer and the environment, so that accepting
// it again after either changed supersedes it, as a PNG's digest is.
int accept_vector(const golden::Candidate& c, const golden::Pixels& raster, const std::filesystem::path& golden_dir,
                  const std::string& env, const std::string& reason) {
  const std::filesystem::path file(c.name);
  const std::string stem = file.stem().string();
  const auto format = scene::format_named(file.extension().string().substr(std::min<size_t>(1, file.extension().string().size())));
  if (!format || *format == scene::OutputFormat::png || *format == scene::OutputFormat::pdf_tex) {
    std::fprintf(stderr, "geofig accept: error: %s is a vector figure's report, but not named NAME.pdf or NAME.svg\n", c.name.c_str());
    return 1;
  }
  const std::string rasterized = std::string(scene::format_name(*format)) + " rasterized by " + rasterizer_of(*format);
  std::error_code ec;
  if (!std::filesystem::exists(golden_dir / (stem + ".png"), ec)) {
    std::fprintf(stderr, "geofig accept: error: %s is checked against %s, which is not there: accept %s first\n",
                 c.name.c_str(), (golden_dir / (stem + ".png")).string().c_str(), stem.c_str());
    return 1;
  }
  if (!golden::record_approval(golden_dir / (stem + ".digests"), stem, golden::digest(raster), rasterized + ", " + env, reason)) {
    std::fprintf(stderr, "geofig accept: error: cannot write %s.digests in %s\n", stem.c_str(), golden_dir.string().c_str());
    return 2;
  }
  std::printf("accepted %s (%s, the digest of its raster; %s.png unchanged)\n", c.name.c_str(), golden::digest(raster).c_str(),
              stem.c_str());
  return 0;
}

// An object's name carries the place of its item in the scene as the scene was
// named when it was rendered — absolute where ctest rendered it. A golden's names
// are read by everyone who checks out the repository, so a scene under the
// directory accept runs in (the repository root, as the README runs it) is
// named relative to it, as a check run there names it.
std::map<int, std::string> names_relative_to_here(std::map<int, std::string> names) {
  std::error_code ec;
  const std::string here = std::filesystem::current_path(ec).string() + "/";
  if (ec) return names;
  const std::string absolute = " at " + here;
  for (auto& [id, name] : names) {
    for (auto at = name.find(absolute); at != std::string::npos; at = name.find(absolute, at)) name.erase(at + 4, here.size());
  }
  return names;
}

// Copies the candidate of `c` from its report folder into the goldens
// and records its approval. Returns the exit status (0, or 1/2 with a message).
int accept_one(const golden::Candidate& c, const std::filesystem::path& golden_dir, const std::string& reason) {
  const std::string& name = c.name;
  const std::filesystem::path& from = c.report_dir;
  const auto candidate = from / name / "actual.png";
  std::string error;
  const auto px = golden::read_png(candidate, &error);
  if (!px) {
    std::fprintf(stderr, "geofig accept: error: the candidate %s is unreadable (%s)\n", candidate.string().c_str(), error.c_str());
    return 1;
  }
  std::string env = "unknown environment";
  if (std::ifstream e(from / "environment.txt"); e) std::getline(e, env);
  if (c.vector) return accept_vector(c, *px, golden_dir, env, reason);
  std::error_code ec;
  std::filesystem::create_directories(golden_dir, ec);
  std::filesystem::copy_file(candidate, golden_dir / (name + ".png"), std::filesystem::copy_options::overwrite_existing, ec);
  if (!ec && std::filesystem::exists(from / name / "ids.png")) {
    std::filesystem::copy_file(from / name / "ids.png", golden_dir / (name + ".ids.png"), std::filesystem::copy_options::overwrite_existing,
                               ec);
  }
  if (!ec && std::filesystem::exists(from / name / "names.txt")) {
    golden::write_names(golden_dir / (name + ".names.txt"), names_relative_to_here(golden::read_names(from / name / "names.txt")));
  }
  if (ec) {
    std::fprintf(stderr, "geofig accept: error: cannot write into %s: %s\n", golden_dir.string().c_str(), ec.message().c_str());
    return 2;
  }
  if (!golden::record_approval(golden_dir / (name + ".digests"), name, golden::digest(*px), env, reason)) {
    std::fprintf(stderr, "geofig accept: error: cannot write %s.digests in %s\n", name.c_str(), golden_dir.string().c_str());
    return 2;
  }
  std::printf("accepted %s (%s)\n", name.c_str(), golden::digest(*px).c_str());
  return 0;
}
}  // namespace

int accept_command(const Args& args) {
  std::vector<OptionSpec> specs = GoldenLocations::specs();
  specs.push_back({"--reason", "", "WHY"});
  specs.push_back({"--all", "", ""});
  Options given;
  if (const auto r = parse_options("accept", specs, args, kAcceptHelp, given); r != ParseResult::ok) return exit_status(r);
  GoldenLocations at;
  at.read(given);
  const std::string reason = given.value("--reason").value_or("");
  const bool all = given.has("--all");
  if (const char* ci = std::getenv("CI"); ci && *ci && std::string(ci) != "false") {
    std::fprintf(stderr, "geofig accept: error: CI never accepts a golden; accept on a workstation after looking at it\n");
    return 1;
  }
  if ((given.operands.empty() == !all) || at.golden_dir.empty() || reason.find_first_not_of(" \t") == std::string::npos) {
    std::fprintf(stderr, "geofig accept: error: name the goldens (or --all), --golden DIR and --reason (why the candidate is right)\n");
    return 1;
  }
  std::vector<golden::Candidate> chosen;
  if (all) {
    chosen = golden::failed_candidates(at.report_dir);
    if (chosen.empty()) {
      std::fprintf(stderr, "geofig accept: error: no failed candidates in %s (a check that passed leaves none)\n",
                   at.report_dir.string().c_str());
      return 1;
    }
    std::printf("accepting %zu candidate%s:\n", chosen.size(), chosen.size() == 1 ? "" : "s");
    for (const auto& c : chosen) std::printf("  %s  (%s)\n", c.name.c_str(), (c.report_dir / c.name).string().c_str());
  } else {
    for (const auto& n : given.operands) {
      const auto from = candidate_folder(at.report_dir, n);
      if (!from) {
        std::fprintf(stderr,
                     "geofig accept: error: no candidate for %s in %s (looked for %s and %s); name the report of the "
                     "check that failed with --report DIR\n",
                     n.c_str(), at.report_dir.string().c_str(), (at.report_dir / n / "actual.png").string().c_str(),
                     (at.report_dir / n / n / "actual.png").string().c_str());
        return 1;
      }
      chosen.push_back(golden::Candidate{n, *from, golden::report_is_vector(*from / n / "report.json")});
    }
  }
  for (const auto& c : chosen) {
    if (const int status = accept_one(c, at.golden_dir, reason)) return status;
  }
  return 0;
}

}  // namespace geofig::cli
