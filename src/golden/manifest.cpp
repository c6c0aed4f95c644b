#include "golden/manifest.h"

#include <fstream>
#include <sstream>

namespace geofig::golden {

std::set<std::string> read_approved_digests(const std::filesystem::path& manifest) {
  std::set<std::string> out;
  std::ifstream in(manifest);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string d;
    if (ss >> d) out.insert(d);
  }
  return out;
}

}  // namespace geofig::golden
