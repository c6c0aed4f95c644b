#include "vector/svg_alt.h"

#include <algorithm>
#include <stdexcept>

namespace geofig::vector {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<uint8_t> with_svg_alt(const std::vector<uint8_t>& svg, const std::string& title, const std::string& description) {
  if (title.empty() && description.empty()) return svg;
  const std::string root = "<svg";
  const auto start = std::search(svg.begin(), svg.end(), root.begin(), root.end());
  const auto end = std::find(start, svg.end(), uint8_t('>'));
  // Cairo always writes one root element; a document without it is a bug here, not bad input.
  if (start == svg.end() || end == svg.end()) throw std::runtime_error("the SVG has no root element to give its alt text");
  std::string children = "\n<title>" + xml_escaped(title.empty() ? description : title) + "</title>";
  if (!description.empty() && description != title) children += "\n<desc>" + xml_escaped(description) + "</desc>";
  const std::string role = " role=\"img\"";
  std::vector<uint8_t> out(svg.begin(), end);
  out.insert(out.end(), role.begin(), role.end());
  out.push_back('>');
  out.insert(out.end(), children.begin(), children.end());
  out.insert(out.end(), end + 1, svg.end());
  return out;
}

}  // namespace geofig::vector
