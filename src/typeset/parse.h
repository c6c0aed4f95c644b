// Parses a label: plain text with $…$ math, or bare math. Every command the
// notes use is known; anything else is an error naming its column, never
// silently dropped.
#pragma once

#include <string>
#include <variant>

#include "typeset/ast.h"

namespace geofig::typeset {

struct ParseError {
  int column;  // 1-based
  std::string message;
};

// A label without '$' is math throughout ("\vec{b}_1"); one with '$' is
// text with math between the dollars ("the point $P''$").
std::variant<Node, ParseError> parse_label(const std::string& source);

}  // namespace geofig::typeset
