// Reading YAML nodes with positions: every accessor reports bad input at the
// node's own file:line:col.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "scene/diagnostic.h"
#include "scene/expression.h"
#include "scene/figure.h"

namespace geofig::typeset {
class Macros;
}

namespace geofig::scene {

class Reader {
 public:
  Reader(std::string file, Environment& env) : file_(std::move(file)), env_(env) {}

  Position at(const YAML::Node& n) const;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& message) const;

  Value value(const YAML::Node& n) const;  // an expression, or a sequence of them as a vector
  double number(const YAML::Node& n) const;
  // A whole number in [lo, hi]; "WHAT is a whole number from LO to HI" otherwise.
  int whole(const YAML::Node& n, int lo, int hi, const std::string& what) const;
  Vec3 vector(const YAML::Node& n) const;  // a vector of space; one of the plane at z = 0
  Value plane_or_space_vector(const YAML::Node& n) const;  // a Vec2 or a Vec3, as written
  Mat3 matrix(const YAML::Node& n) const;  // rows
  std::string word(const YAML::Node& n) const;
  bool boolean(const YAML::Node& n) const;
  Color color(const YAML::Node& n) const;  // "#rrggbb[aa]" or a palette name
  LabelSpec label(const YAML::Node& n, Placement placement) const;  // checks the TeX now
  // A label's `size:`, in points: a number of them or a length with a unit.
  double label_size_pt(const YAML::Node& n) const;
  Placement placement(const YAML::Node& n) const;
  HiddenStyle hidden(const YAML::Node& n) const;

  // The named object `n` refers to; "not defined, did you mean" when there is none.
  const Record& object(const YAML::Node& n) const;

  // The keys of a map must be among `allowed`; otherwise "unknown field, did you mean".
  void check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed, const char* what) const;
  // "unknown field 'KEY' in WHAT", with a did-you-mean from `allowed` or the hint that YAML cut an expression.
  [[noreturn]] void fail_unknown_field(const YAML::Node& key, const std::string& what, const std::vector<std::string>& allowed) const;

  const std::string& file() const { return file_; }

  // The figure style's macros, once read: label() expands them before it checks the TeX.
  const typeset::Macros* macros = nullptr;
  // The figure style's own colours, found by color() before the lecture palette's.
  const std::vector<std::pair<std::string, Color>>* palette = nullptr;

  // Evaluates a point expression at every animation frame up to the current
  // one (set by the loader; empty outside an animation).
  std::function<std::vector<Vec3>(const YAML::Node& point)> trail;
  Environment& env() { return env_; }
  const Environment& env() const { return env_; }

 private:
  std::string file_;
  Environment& env_;
};

// "; ... quote it" when `n` is a plain scalar whose brackets do not match:
// in a flow map or list, {k: range(1, 7)}, YAML ends an unquoted scalar at
// the first comma, so the expression arrives cut in two ('range(1' and the
// key '7)'). Empty otherwise.
std::string cut_at_comma_hint(const YAML::Node& n);

// The lecture palette: one set of colours for the whole set of figures.
const std::vector<std::pair<std::string, Color>>& palette();

}  // namespace geofig::scene
