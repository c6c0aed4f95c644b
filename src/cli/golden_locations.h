// Where `geofig check` and `geofig accept` find the goldens and the report: the two options
// they share, the report's default directory, and the file in it that names the environment
// check rendered in (accept records it beside the accepted digest).
#pragma once

#include <filesystem>

#include "cli/commands.h"
#include "cli/options.h"

namespace geofig::cli {

struct GoldenLocations {
  std::filesystem::path golden_dir;
  std::filesystem::path report_dir = "check-report";

  // The two options, for a command's option table.
  static std::vector<OptionSpec> specs() { return {{"--golden", "", "DIR"}, {"--report", "", "DIR"}}; }
  // Reads --golden and --report from what was given.
  void read(const Options& given) {
    if (auto v = given.value("--golden")) golden_dir = *v;
    if (auto v = given.value("--report")) report_dir = *v;
  }

  std::filesystem::path environment_file() const { return report_dir / "environment.txt"; }
};

}  // namespace geofig::cli
