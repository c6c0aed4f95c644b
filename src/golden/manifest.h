// The approved digests of a golden image: a text file beside it
// (NAME.digests), one digest per line followed by a note (the platform that
// rendered it and why it was accepted). A second platform's rendering is
// approved by adding its digest, without loosening any threshold.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace geofig::golden {

std::set<std::string> read_approved_digests(const std::filesystem::path& manifest);

}  // namespace geofig::golden
