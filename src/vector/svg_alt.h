// A figure's alt text in its SVG. Cairo's SVG surface writes no metadata, so
// it is added to the finished document: role="img" on the root element (one
// image to a screen reader, WAI-ARIA 1.2), and <title> and <desc> as its
// first children (SVG 1.1, § 5.4), the text escaped for XML.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace geofig::vector {

// Text as XML character data (&, < and > escaped).
std::string xml_escaped(const std::string& text);

// The SVG unchanged when both are empty; <desc> left out when it would repeat the title.
std::vector<uint8_t> with_svg_alt(const std::vector<uint8_t>& svg, const std::string& title, const std::string& description);

}  // namespace geofig::vector
