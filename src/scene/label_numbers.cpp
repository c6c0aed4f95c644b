#include "scene/label_numbers.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace geofig::scene {

namespace {

// printf of one double with `digits`, every character of it: %.0f of 1e70
// is 71 characters and %.17f of 1e308 326, so no fixed buffer holds them all.
std::string printed(const char* spec, int digits, double v) {
  const int n = std::snprintf(nullptr, 0, spec, digits, v);
  std::string s(size_t(std::max(n, 0)) + 1, '\0');
  std::snprintf(s.data(), s.size(), spec, digits, v);
  s.pop_back();
  return s;
}

// FORMAT: `.Nf`, `.Ng`, `.Ne` or `d`; empty: at most three decimals, trimmed.
std::string formatted(double v, const std::string& format, const Position& at) {
  if (format.empty()) {
    std::string s = printed("%.*f", 3, v);
    if (s.find('.') != std::string::npos) {
      s.erase(s.find_last_not_of('0') + 1);
      if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
  }
  if (format == "d") {
    const std::string s = printed("%.*f", 0, v);
    return s == "-0" ? "0" : s;
  }
  const char kind = format.back();
  int digits = -1;
  if (format.size() >= 3 && format[0] == '.' && (kind == 'f' || kind == 'g' || kind == 'e')) {
    const std::string n = format.substr(1, format.size() - 2);
    if (!n.empty() && n.size() <= 2 && n.find_first_not_of("0123456789") == std::string::npos) digits = std::stoi(n);
  }
  if (digits < 0 || digits > 17) {
    throw SceneError(at, "unknown number format '" + format + "' (.2f, .3g, .1e or d)");
  }
  const char spec[] = {'%', '.', '*', kind, '\0'};
  std::string s = printed(spec, digits, v);
  // 1.5e-05 -> 1.5 \times 10^{-5}: TeX, as a textbook writes it.
  if (const size_t e = s.find('e'); e != std::string::npos) {
    const int exponent = std::stoi(s.substr(e + 1));
    s = s.substr(0, e) + " \\times 10^{" + std::to_string(exponent) + "}";
  }
  return s;
}

}  // namespace

std::string with_numbers(const std::string& text, const Environment& env, const Position& at) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const size_t open = text.find("{=", i);
    if (open == std::string::npos) break;
    out += text.substr(i, open - i);
    // The matching brace, counting those of a vector literal or a call inside.
    int depth = 0;
    size_t close = std::string::npos;
    for (size_t j = open + 2; j < text.size(); ++j) {
      if (text[j] == '{') ++depth;
      if (text[j] == '}' && depth-- == 0) {
        close = j;
        break;
      }
    }
    Position here = at;
    here.column += int(open);
    if (close == std::string::npos) throw SceneError(here, "'{=' without its closing '}'");
    std::string inside = text.substr(open + 2, close - open - 2);
    std::string format;
    const size_t expr_offset = open + 2;
    Position format_at = at;
    if (const size_t colon = inside.rfind(':'); colon != std::string::npos) {
      format = inside.substr(colon + 1);
      const size_t lead = std::min(format.find_first_not_of(' '), format.size());
      format_at.column += int(expr_offset + colon + 1 + lead);
      format.erase(0, lead);
      format.erase(format.find_last_not_of(' ') + 1);
      inside = inside.substr(0, colon);
    }
    const size_t lead = inside.find_first_not_of(' ');
    if (lead == std::string::npos) throw SceneError(here, "'{= }' holds no expression");
    inside.erase(0, lead);
    inside.erase(inside.find_last_not_of(' ') + 1);
    Position expr_at = at;
    expr_at.column += int(expr_offset + lead);
    const Value v = evaluate(inside, env, expr_at);
    auto show = [&](double d) {
      if (!std::isfinite(d)) throw SceneError(expr_at, "the value is not a finite number");
      return formatted(d, format, format_at);
    };
    // A tuple of as many numbers as the value has: (x, y) of the plane, (x, y, z), (q1, q2, q3, q4).
    auto tuple = [&](const auto& x) {
      std::string t = "(";
      for (Eigen::Index k = 0; k < x.size(); ++k) t += (k ? ", " : "") + show(x(k));
      return t + ")";
    };
    auto matrix = [&](const auto& m) {
      std::string t = "\\begin{bmatrix}";
      for (Eigen::Index row = 0; row < m.rows(); ++row) {
        for (Eigen::Index col = 0; col < m.cols(); ++col) t += (col ? " & " : " ") + show(m(row, col));
        t += row + 1 < m.rows() ? " \\\\" : " ";
      }
      return t + "\\end{bmatrix}";
    };
    if (const double* d = std::get_if<double>(&v)) {
      out += show(*d);
    } else if (const Vec3* x = std::get_if<Vec3>(&v)) {
      out += tuple(*x);
    } else if (const Vec2* x2 = std::get_if<Vec2>(&v)) {
      out += tuple(*x2);
    } else if (const Quaternion* q = std::get_if<Quaternion>(&v)) {
      out += tuple(*q);
    } else if (const Mat3* m = std::get_if<Mat3>(&v)) {
      out += matrix(*m);
    } else if (const Mat2* m2 = std::get_if<Mat2>(&v)) {
      out += matrix(*m2);
    } else {
      throw SceneError(expr_at, "a label shows numbers, vectors, quaternions and matrices; this is " + std::string(type_name(v)));
    }
    i = close + 1;
  }
  return out + text.substr(std::min(i, text.size()));
}

std::string formatted_number(double v, const std::string& format, const Position& at) { return formatted(v, format, at); }

}  // namespace geofig::scene
