#include "vector/svg_ids.h"

#include <cctype>
#include <map>
#include <string>

namespace geofig::vector {

namespace {
// The names Cairo 1.16's SVG surface numbers: a word, then digits (glyphs
// are `glyph<font>-<glyph>`, numbered per document already, and not used:
// labels are paths).
constexpr const char* kNumbered[] = {"surface", "image", "clip", "mask", "pattern", "linear", "radial", "source"};
}  // namespace

std::vector<uint8_t> renumber_svg_ids(const std::vector<uint8_t>& svg) {
  const std::string in(svg.begin(), svg.end());
  std::string out;
  out.reserve(in.size());
  std::map<std::string, std::map<std::string, int>> renamed;  // prefix -> old number -> new one
  size_t i = 0;
  while (i < in.size()) {
    // An id or a reference: id="X", #X (in url(#X) and xlink:href="#X").
    const bool starts_name = (i >= 4 && in.compare(i - 4, 4, "id=\"") == 0) || (i >= 1 && in[i - 1] == '#');
    bool done = false;
    if (starts_name) {
      for (const char* prefix : kNumbered) {
        const std::string p(prefix);
        if (in.compare(i, p.size(), p) != 0) continue;
        size_t j = i + p.size();
        while (j < in.size() && std::isdigit(static_cast<unsigned char>(in[j]))) ++j;
        if (j == i + p.size()) break;
        auto& numbers = renamed[p];
        const std::string old = in.substr(i + p.size(), j - i - p.size());
        const auto [it, fresh] = numbers.emplace(old, int(numbers.size()) + 1);
        out += p + std::to_string(it->second);
        i = j;
        done = true;
        break;
      }
    }
    if (!done) out += in[i++];
  }
  return std::vector<uint8_t>(out.begin(), out.end());
}

}  // namespace geofig::vector
