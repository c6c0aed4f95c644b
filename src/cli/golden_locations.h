// Where `geofig check` and `geofig accept` find the goldens and the report: the two options
// they share, the report's default directory, and the file in it that names the environment
// check rendered in (accept records it beside the accepted digest).
#pragma once

#include <filesystem>

#include "cli/commands.h"

namespace geofig::cli {

struct GoldenLocations {
  std::filesystem::path golden_dir;
  std::filesystem::path report_dir = "check-report";

  // Takes `--golden DIR` or `--report DIR` at args[i], moving i onto the value; false otherwise.
  bool take_option(const Args& args, size_t& i) {
    if (i + 1 >= args.size()) return false;
    if (args[i] == "--golden") {
      golden_dir = args[++i];
    } else if (args[i] == "--report") {
      report_dir = args[++i];
    } else {
      return false;
    }
    return true;
  }

  std::filesystem::path environment_file() const { return report_dir / "environment.txt"; }
};

}  // namespace geofig::cli
