#include "scene/loops.h"

#include <charconv>
#include <cmath>

#include "base/limits.h"

namespace geofig::scene {

bool is_loop(const YAML::Node& item) { return item.IsMap() && item["for"]; }

namespace {

// The arguments of `name(a, b, ...)` in `text`, split at its top-level commas,
// each with its offset in `text`; nullopt when `text` is not such a call.
std::optional<std::vector<std::pair<std::string, size_t>>> call_arguments(const std::string& text, const std::string& name) {
  size_t start = text.find_first_not_of(' ');
  if (start == std::string::npos || text.compare(start, name.size() + 1, name + "(") != 0) return std::nullopt;
  const size_t open = start + name.size();
  const size_t close = text.find_last_not_of(' ');
  if (text[close] != ')') return std::nullopt;
  std::vector<std::pair<std::string, size_t>> args;
  int depth = 0;
  size_t from = open + 1;
  for (size_t i = open + 1; i < close; ++i) {
    const char ch = text[i];
    if (ch == '(' || ch == '[') ++depth;
    if (ch == ')' || ch == ']') --depth;
    if (ch == ',' && depth == 0) {
      args.emplace_back(text.substr(from, i - from), from);
      from = i + 1;
    }
  }
  args.emplace_back(text.substr(from, close - from), from);
  return args;
}

// The message of an error in one iteration, with the values it had: "division
// by zero (for k = 3)"; an error in a nested loop lists the outer values
// first, "(for k = 3, j = 1)".
std::string with_loop_values(const std::string& message, const std::vector<std::pair<std::string, std::vector<double>>>& axes,
                             const std::vector<size_t>& index) {
  std::string values;
  for (size_t i = 0; i < axes.size(); ++i) {
    char shortest[32];
    const auto end = std::to_chars(shortest, shortest + sizeof shortest, axes[i].second[index[i]]).ptr;
    values += (i ? ", " : "") + axes[i].first + " = " + std::string(shortest, end);
  }
  static const std::string kMarker = " (for ";
  if (message.size() > 1 && message.back() == ')') {
    if (const size_t inner = message.rfind(kMarker); inner != std::string::npos) {
      return message.substr(0, inner + kMarker.size()) + values + ", " + message.substr(inner + kMarker.size());
    }
  }
  return message + kMarker + values + ")";
}

}  // namespace

std::vector<double> loop_values(const Reader& r, const YAML::Node& range) {
  std::vector<double> values;
  auto too_many = [&] {
    r.fail(range, "the loop has more than the limit of " + std::to_string(base::kMaxLoopValues) + " values");
  };
  if (range.IsSequence()) {
    if (range.size() > base::kMaxLoopValues) too_many();
    for (const auto& v : range) values.push_back(r.number(v));
    return values;
  }
  const std::string text = range.IsScalar() ? range.Scalar() : "";
  const Position at = r.at(range);
  auto number = [&](const std::pair<std::string, size_t>& arg) {
    Position p = at;
    p.column += int(arg.second) + (range.Tag() == "!" ? 1 : 0);
    const Value v = evaluate(arg.first, r.env(), p);
    if (!std::holds_alternative<double>(v)) throw SceneError(p, "a loop bound is a number");
    return std::get<double>(v);
  };
  if (auto args = call_arguments(text, "range")) {
    if (args->empty() || args->size() > 3) r.fail(range, "range takes (n), (a, b) or (a, b, step)");
    const double a = args->size() == 1 ? 0 : number((*args)[0]);
    const double b = number((*args)[args->size() == 1 ? 0 : 1]);
    const double step = args->size() == 3 ? number((*args)[2]) : 1;
    if (!(step != 0) || !std::isfinite(step)) r.fail(range, "the step of a range is a non-zero number");
    const double n = std::ceil((b - a) / step);
    if (!(n <= double(base::kMaxLoopValues))) too_many();
    for (int i = 0; i < int(n); ++i) values.push_back(a + i * step);
    return values;
  }
  if (auto args = call_arguments(text, "linspace")) {
    if (args->size() != 3) r.fail(range, "linspace takes (a, b, n): n values from a to b, both included");
    const double a = number((*args)[0]), b = number((*args)[1]), n = number((*args)[2]);
    if (!(n >= 1 && n == std::floor(n))) r.fail(range, "the n of linspace(a, b, n) is a whole number of at least 1");
    if (!(n <= double(base::kMaxLoopValues))) too_many();
    for (int i = 0; i < int(n); ++i) values.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
    return values;
  }
  r.fail(range, "a loop's values are a list, range(n), range(a, b[, step]) or linspace(a, b, n)" + cut_at_comma_hint(range));
}

void for_each_iteration(Reader& r, const YAML::Node& loop, int depth, const char* body_key,
                        const std::function<void(const YAML::Node& body)>& body) {
  r.check_keys(loop, {"for", body_key}, "a loop");
  if (depth >= base::kMaxLoopNesting) {
    r.fail(loop, "loops nest deeper than the limit of " + std::to_string(base::kMaxLoopNesting));
  }
  const YAML::Node vars = loop["for"];
  if (!vars.IsMap() || vars.size() == 0) r.fail(vars, "for is a map of variables to their values: {k: range(5)}");
  const YAML::Node draw = loop[body_key];
  const bool is_draw = std::string(body_key) == "draw";
  if (!draw || (is_draw ? !draw.IsSequence() : !draw.IsMap()) || draw.size() == 0) {
    r.fail(loop, is_draw ? "a loop needs the items it repeats, draw: [...]" : "a loop needs the objects it defines, let: {...}");
  }
  Environment& env = r.env();
  std::vector<std::pair<std::string, std::vector<double>>> axes;
  size_t combinations = 1;
  for (const auto& kv : vars) {
    const std::string name = kv.first.Scalar();
    const bool identifier = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                            name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") ==
                                std::string::npos;
    if (!identifier) r.fail(kv.first, "a loop variable is a name of letters, digits and _");
    if (env.params.count(name) || env.objects.count(name)) {
      r.fail(kv.first, "'" + name + "' is already a parameter or an object of the scene; name the loop variable otherwise");
    }
    axes.emplace_back(name, loop_values(r, kv.second));
    combinations *= std::max<size_t>(1, axes.back().second.size());
    if (combinations > base::kMaxLoopValues) {
      r.fail(vars, "the loop has more than the limit of " + std::to_string(base::kMaxLoopValues) + " values");
    }
  }
  // Odometer over the variables, the first outermost.
  std::vector<size_t> index(axes.size(), 0);
  for (const auto& a : axes) if (a.second.empty()) return;
  for (;;) {
    for (size_t i = 0; i < axes.size(); ++i) env.params[axes[i].first] = axes[i].second[index[i]];
    try {
      body(draw);
    } catch (const SceneError& e) {
      throw SceneError(e.at(), with_loop_values(e.message(), axes, index));
    }
    size_t i = axes.size();
    while (i > 0 && ++index[i - 1] == axes[i - 1].second.size()) index[--i] = 0;
    if (i == 0) break;
  }
  for (const auto& a : axes) env.params.erase(a.first);
}

}  // namespace geofig::scene
