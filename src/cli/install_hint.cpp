#include "cli/install_hint.h"

#include <filesystem>

namespace geofig::cli {

namespace {

// The build folder and source tree this executable was built in (set by
// src/cli/CMakeLists.txt). An installed copy runs from elsewhere; a build
// folder whose source tree is gone has no script to offer either.
bool running_from_source_tree() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) return false;
  const fs::path build = fs::weakly_canonical(GEOFIG_BUILD_DIR, ec);
  if (ec || exe.parent_path() != build) return false;
  return fs::is_regular_file(fs::path(GEOFIG_SOURCE_DIR) / "scripts" / "setup.sh", ec);
}

}  // namespace

std::string install_hint(const std::string& debian_package) {
  if (running_from_source_tree()) return "scripts/setup.sh test installs it";
  return "apt install " + debian_package + " installs it";
}

}  // namespace geofig::cli
