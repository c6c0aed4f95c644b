#include "golden/manifest.h"

#include <fstream>
#include <sstream>
#include <vector>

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

bool record_approval(const std::filesystem::path& manifest, const std::string& name, const std::string& digest,
                     const std::string& environment, const std::string& reason) {
  std::vector<std::string> lines;
  {
    std::ifstream in(manifest);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  if (lines.empty()) {
    lines.push_back("# Approved digests of " + name + ".png (decoded RGBA pixels and size).");
    lines.push_back("# digest            platform; why accepted");
  }
  for (std::string& line : lines) {
    if (line.empty() || line[0] == '#') continue;
    // "<digest>    <environment>; <reason>"
    const size_t start = line.find_first_not_of(' ', line.find(' '));
    if (start != std::string::npos && line.compare(start, environment.size() + 1, environment + ";") == 0) {
      line = "# superseded: " + line;
    }
  }
  lines.push_back(digest + "    " + environment + "; " + reason);
  const std::filesystem::path tmp = manifest.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    for (const std::string& line : lines) out << line << "\n";
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, manifest, ec);
  return !ec;
}

}  // namespace geofig::golden
