// JSON text for what geofig prints or serves as JSON (inspect, serve).
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace geofig::cli {

// The shortest decimal that reads back to the same double (std::to_chars),
// so a number printed is the core's number, not a rounding of it. Values are
// finite: the scene refuses infinities and NaNs before. A negative zero
// prints as 0: its sign is the arithmetic's (sin of −0, a product by −1), not
// a value a reader can use, and `-0` in a rotation2d(0) reads as a mistake.
inline std::string json_number(double v) {
  if (v == 0) v = 0;  // -0 == 0: drops the sign
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

// A JSON string: quotes, backslashes and control characters (a diagnostic's
// line breaks) escaped; other bytes (UTF-8) as they are.
inline std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '\n') {
      o += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      o += u;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

}  // namespace geofig::cli
