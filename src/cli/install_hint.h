#pragma once
// How to get a program geofig runs but does not ship (pdftocairo,
// rsvg-convert), said the way this geofig was installed: run from the build
// folder of a source tree, the tree's scripts/setup.sh installs it; installed
// (the .deb, or `cmake --install` into a prefix), there is no such script, and
// the Debian package is named instead.

#include <string>

namespace geofig::cli {

// "scripts/setup.sh test installs it" or "apt install DEBIAN_PACKAGE installs it".
std::string install_hint(const std::string& debian_package);

}  // namespace geofig::cli
