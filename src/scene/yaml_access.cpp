#include "scene/yaml_access.h"

#include <cmath>

#include "base/hex_color.h"
#include "base/limits.h"
#include "scene/color_expression.h"
#include "scene/label_numbers.h"
#include "scene/page_length.h"
#include "scene/style.h"
#include "typeset/macros.h"

namespace geofig::scene {

const std::vector<std::pair<std::string, Color>>& palette() { return lecture_style().palette; }

Position Reader::at(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  return Position{file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

void Reader::fail(const YAML::Node& n, const std::string& message) const { throw SceneError(at(n), message); }

std::string cut_at_comma_hint(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() != "?") return "";  // "?" is yaml-cpp's tag of a plain scalar
  int open = 0;
  for (const char c : n.Scalar()) open += (c == '(' || c == '[') - (c == ')' || c == ']');
  if (open == 0) return "";
  return "; YAML cut an expression at a comma here, as it does in an unquoted flow map {...} or list [...]: quote the "
         "whole expression, 'f(a, b)'";
}

Value Reader::value(const YAML::Node& n) const {
  if (n.IsSequence()) {
    std::vector<double> xs;
    for (const auto& e : n) xs.push_back(number(e));
    if (xs.size() == 2) return Vec2(xs[0], xs[1]);  // a vector of the plane
    if (xs.size() != 3) fail(n, "a vector has 2 or 3 coordinates, this one has " + std::to_string(xs.size()));
    return Vec3(xs[0], xs[1], xs[2]);
  }
  if (!n.IsScalar()) fail(n, "expected a number, a vector or an expression");
  Position p = at(n);
  const std::string text = n.Scalar();
  if (n.Tag() == "!") p.column += 1;  // a quoted scalar starts after its quote
  try {
    return evaluate(text, env_, p);
  } catch (const SceneError& e) {
    const std::string hint = cut_at_comma_hint(n);
    if (hint.empty()) throw;
    throw SceneError(e.at(), e.message() + hint);
  }
}

double Reader::number(const YAML::Node& n) const {
  const Value v = value(n);
  if (auto* d = std::get_if<double>(&v)) return *d;
  fail(n, std::string("expected a number, found ") + type_name(v));
}

int Reader::whole(const YAML::Node& n, int lo, int hi, const std::string& what) const {
  const double v = number(n);
  // Compared as a double first: converting 1e19 or NaN to int is undefined.
  if (!(v >= lo && v <= hi) || v != std::floor(v)) {
    fail(n, what + " is a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return int(v);
}

Value Reader::plane_or_space_vector(const YAML::Node& n) const {
  const Value v = value(n);
  if (std::holds_alternative<Vec2>(v) || std::holds_alternative<Vec3>(v)) return v;
  fail(n, std::string("expected a vector, found ") + type_name(v));
}

Vec3 Reader::vector(const YAML::Node& n) const { return std::get<Vec3>(embedded(plane_or_space_vector(n))); }

Mat3 Reader::matrix(const YAML::Node& n) const {
  if (n.IsScalar()) {
    const Value v = embedded(value(n));
    if (auto* m = std::get_if<Mat3>(&v)) return *m;
    fail(n, std::string("expected a 3x3 matrix, found ") + type_name(value(n)));
  }
  if (!n.IsSequence() || n.size() != 3) fail(n, "a matrix is three rows of three numbers");
  Mat3 m;
  for (int i = 0; i < 3; ++i) {
    if (!n[i].IsSequence() || n[i].size() != 3) fail(n[i], "a matrix row has three numbers");
    for (int j = 0; j < 3; ++j) m(i, j) = number(n[i][j]);
  }
  return m;
}

std::string Reader::word(const YAML::Node& n) const {
  if (!n.IsScalar()) fail(n, "expected a word");
  return n.Scalar();
}

bool Reader::boolean(const YAML::Node& n) const {
  const std::string w = word(n);
  if (w == "true" || w == "yes" || w == "on") return true;
  if (w == "false" || w == "no" || w == "off") return false;
  fail(n, "expected true or false, found '" + w + "'");
}

namespace {

// A name of the figure style's own colours (`own`, may be null) or of the
// lecture palette, or #rrggbb[aa], refused at `at`.
Color named_color(const std::string& w, const Position& at, const std::vector<std::pair<std::string, Color>>* own) {
  if (!w.empty() && w[0] == '#') {
    const auto c = base::parse_hex_color(w);
    if (!c) throw SceneError(at, "'" + w + "' is not a colour (#rrggbb or #rrggbbaa)");
    return Color{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
  }
  std::vector<std::string> names;
  if (own) {
    for (const auto& [k, c] : *own) {
      if (k == w) return c;
      names.push_back(k);
    }
  }
  for (const auto& [k, c] : scene::palette()) {
    if (k == w) return c;
    names.push_back(k);
  }
  const std::string guess = closest(w, names);
  throw SceneError(at, "unknown colour '" + w + "'" + (guess.empty() ? " (a palette name or #rrggbb)" : "; did you mean '" + guess + "'?"));
}

}  // namespace

Color Reader::color(const YAML::Node& n) const {
  const std::string w = word(n);
  const auto named = [own = palette](const std::string& name, const Position& where) { return named_color(name, where, own); };
  if (w.find('(') == std::string::npos) return named(w, at(n));
  Position p = at(n);
  if (n.Tag() == "!") p.column += 1;  // a quoted scalar starts after its quote
  return color_expression(w, env_, p, named);
}

Placement Reader::placement(const YAML::Node& n) const {
  static const std::vector<std::pair<std::string, Placement>> names = {
      {"auto", Placement::automatic}, {"center", Placement::center}, {"above", Placement::above}, {"below", Placement::below},
      {"left", Placement::left}, {"right", Placement::right}, {"above_left", Placement::above_left},
      {"above_right", Placement::above_right}, {"below_left", Placement::below_left},
      {"below_right", Placement::below_right}};
  const std::string w = word(n);
  std::vector<std::string> all;
  for (const auto& [k, p] : names) {
    if (k == w) return p;
    all.push_back(k);
  }
  const std::string guess = closest(w, all);
  std::string listed;
  for (const auto& k : all) listed += (listed.empty() ? "" : ", ") + k;
  fail(n, "unknown placement '" + w + "'" + (guess.empty() ? " (" + listed + ")" : "; did you mean '" + guess + "'?"));
}

HiddenStyle Reader::hidden(const YAML::Node& n) const {
  const std::string w = word(n);
  if (w == "hide") return HiddenStyle::hide;
  if (w == "dashed") return HiddenStyle::dashed;
  if (w == "faded") return HiddenStyle::faded;
  if (w == "on_top") return HiddenStyle::on_top;
  fail(n, "hidden must be hide, dashed, faded or on_top, not '" + w + "'");
}

double Reader::label_size_pt(const YAML::Node& n) const {
  // A number is points, as the style's `label`; a length with a unit is one on
  // the page (not px: a label keeps its size on the page at any dpi).
  const char* what = "a label's size is a length on the page from 2 to 200 pt: 8, 8pt, 3 mm";
  double pt = 0;
  if (const auto unit = n.IsScalar() ? unit_suffix(n.Scalar()) : std::nullopt) {
    const auto length = parse_page_length(n.Scalar(), false);
    if (!length || !length->physical) fail(n, what);
    pt = length->value * 72.0;
  } else {
    pt = number(n);
  }
  if (!(pt >= 2 && pt <= 200)) fail(n, what);
  return pt;
}

LabelSpec Reader::label(const YAML::Node& n, Placement placement) const {
  LabelSpec l;
  l.placement = placement;
  YAML::Node text = n;
  if (n.IsMap()) {
    check_keys(n, {"text", "placement", "size"}, "label");
    text.reset(n["text"]);  // not `=`: yaml-cpp assignment would overwrite the node text aliases
    if (!text) fail(n, "a label needs its text");
    if (n["placement"]) l.placement = this->placement(n["placement"]);
    if (n["size"]) l.size_pt = label_size_pt(n["size"]);
  }
  l.at = at(text);
  Position inside = l.at;
  if (text.Tag() == "!") ++inside.column;  // a quoted string: its text starts after the quote
  l.text = with_numbers(word(text), env_, inside);
  // An unsupported command is bad input, reported now at its column.
  auto parsed = typeset::parse_expanded(l.text, macros);
  if (auto* e = std::get_if<typeset::ParseError>(&parsed)) {
    Position p = l.at;
    p.column += e->column - 1 + (text.Tag() == "!" ? 1 : 0);
    throw SceneError(p, "label " + base::quoted(l.text) + ": " + e->message);
  }
  return l;
}

const Record& Reader::object(const YAML::Node& n) const {
  // In a loop, a reference may carry the loop's values: `frame: 'F{= k}'`.
  Position inside = at(n);
  if (n.Tag() == "!") ++inside.column;
  const std::string name = with_numbers(word(n), env_, inside);
  auto it = env_.objects.find(name);
  if (it == env_.objects.end()) {
    std::vector<std::string> known;
    for (const auto& [k, v] : env_.objects) known.push_back(k);
    const std::string guess = closest(name, known);
    fail(n, "'" + name + "' is not defined" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
  }
  return it->second;
}

void Reader::check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed, const char* what) const {
  if (!map.IsMap()) fail(map, std::string(what) + " must be a map of fields");
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok |= key == a;
    if (!ok) fail_unknown_field(kv.first, what, std::vector<std::string>(allowed.begin(), allowed.end()));
  }
}

void Reader::fail_unknown_field(const YAML::Node& key, const std::string& what, const std::vector<std::string>& allowed) const {
  const std::string cut = cut_at_comma_hint(key);  // '7)' of {k: range(1, 7)} is no misspelt field
  const std::string guess = cut.empty() ? closest(key.Scalar(), allowed) : "";
  fail(key, "unknown field '" + key.Scalar() + "' in " + what + (!cut.empty() ? cut : guess.empty() ? "" : "; did you mean '" + guess + "'?"));
}

}  // namespace geofig::scene
