#include "scene/step_range.h"

#include <cctype>
#include <optional>
#include <string>

namespace geofig::scene {

namespace {

// A step's number as written: digits only (a sign or a fraction is no step).
std::optional<int> step_number(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  }
  return std::stoi(text);
}

// One entry: "3", "2-", "-3" or "1-3", marked in `in`.
void mark_range(const Reader& r, const YAML::Node& e, int steps, const char* key, std::vector<bool>& in) {
  const std::string what = std::string(key) + " is a step (3), a range of steps (2-, -3, 1-3) or a list of them ([1, 3])";
  if (!e.IsScalar()) r.fail(e, what);
  std::string text;
  for (char c : e.Scalar()) {
    if (c != ' ') text += c;
  }
  const size_t dash = text.find('-');
  int from = 0, to = 0;
  if (dash == std::string::npos) {
    const auto k = step_number(text);
    if (!k) r.fail(e, what);
    from = to = *k;
  } else {
    const std::string a = text.substr(0, dash), b = text.substr(dash + 1);
    const auto ka = a.empty() ? std::optional<int>(1) : step_number(a);
    const auto kb = b.empty() ? std::optional<int>(steps) : step_number(b);
    if (!ka || !kb || (a.empty() && b.empty())) r.fail(e, what);
    from = *ka;
    to = *kb;
    if (from > to) r.fail(e, std::string(key) + ": the range " + e.Scalar() + " ends before it starts");
  }
  if (from < 1 || to > steps) {
    r.fail(e, std::string(key) + ": " + e.Scalar() + " is outside the figure's steps, 1 to " + std::to_string(steps));
  }
  for (int k = from; k <= to; ++k) in[size_t(k - 1)] = true;
}

}  // namespace

std::vector<bool> read_step_set(const Reader& r, const YAML::Node& n, int steps, const char* key) {
  std::vector<bool> in(size_t(steps), false);
  if (n.IsSequence()) {
    if (n.size() == 0) r.fail(n, std::string(key) + " lists no step");
    for (const YAML::Node& e : n) mark_range(r, e, steps, key, in);
  } else {
    mark_range(r, n, steps, key, in);
  }
  return in;
}

bool item_shown_at_step(const Reader& r, const YAML::Node& item, int steps, int step) {
  const YAML::Node show = item["show"], hide = item["hide"];
  if (!show && !hide) return true;
  if (steps == 0) {
    r.fail(show ? show : hide, std::string(show ? "show" : "hide") +
                                   " names steps of a build, and the figure has none: give it figure: {steps: N}");
  }
  bool shown = true;
  if (show) shown = read_step_set(r, show, steps, "show")[size_t(step - 1)];
  if (hide && read_step_set(r, hide, steps, "hide")[size_t(step - 1)]) shown = false;
  return shown;
}

}  // namespace geofig::scene
