#include "scene/color_expression.h"

#include <cmath>
#include <iterator>
#include <vector>

namespace geofig::scene {

namespace {

// The hues palette(k) cycles through: the palette's colours that are neither
// black, white nor grey, in an order where neighbours differ most.
constexpr const char* kPaletteCycle[] = {"blue", "red", "green", "orange", "purple", "teal", "brown"};

struct Argument {
  std::string text;
  Position at;
};

// The arguments of `name(a, b, c)` split at the commas outside brackets, each
// with its position, blanks trimmed.
std::vector<Argument> split_arguments(const std::string& text, size_t open, const Position& at) {
  std::vector<Argument> args;
  int depth = 0;
  size_t start = open + 1;
  auto push = [&](size_t end) {
    size_t b = start;
    while (b < end && text[b] == ' ') ++b;
    size_t e = end;
    while (e > b && text[e - 1] == ' ') --e;
    Position p = at;
    p.column += int(b);
    args.push_back({text.substr(b, e - b), p});
  };
  for (size_t i = open + 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (depth == 0 && c == ',') {
      push(i);
      start = i + 1;
    }
    depth += (c == '(' || c == '[') - (c == ')' || c == ']');
  }
  push(text.size() - 1);
  return args;
}

double number_argument(const Argument& a, const Environment& env) {
  const Value v = evaluate(a.text, env, a.at);
  if (auto* d = std::get_if<double>(&v)) return *d;
  throw SceneError(a.at, std::string("expected a number, found ") + type_name(v));
}

// A number in [0, 1], for saturations, values and mixing weights.
double fraction(const Argument& a, const Environment& env, const char* what) {
  const double x = number_argument(a, env);
  if (!(x >= 0 && x <= 1)) throw SceneError(a.at, std::string(what) + " is a number from 0 to 1, this is " + std::to_string(x));
  return x;
}

// h in turns (0 red, 1/3 green, 2/3 blue; wrapped, so k / n cycles), s and v
// in [0, 1]: the hexcone of Smith's HSV model.
Color from_hsv(double h, double s, double v) {
  h = (h - std::floor(h)) * 6.0;
  const int sector = int(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  return Color{float(rgb[sector][0]), float(rgb[sector][1]), float(rgb[sector][2]), 1.0f};
}

}  // namespace

Color color_expression(const std::string& text, const Environment& env, const Position& at, const NamedColor& named) {
  const size_t open = text.find('(');
  const std::string f = text.substr(0, open);
  if (text.back() != ')') throw SceneError(at, "a colour expression is hsv(h, s, v), mix(c1, c2, t) or palette(k), ending in ')'");
  const std::vector<Argument> a = split_arguments(text, open, at);
  auto arity = [&](size_t n) {
    if (a.size() != n) throw SceneError(at, f + " takes " + std::to_string(n) + " arguments");
  };
  auto colour = [&](const Argument& c) {
    return c.text.find('(') != std::string::npos ? color_expression(c.text, env, c.at, named) : named(c.text, c.at);
  };
  if (f == "hsv") {
    arity(3);
    return from_hsv(number_argument(a[0], env), fraction(a[1], env, "a saturation"), fraction(a[2], env, "a value"));
  }
  if (f == "mix") {  // (1 - t) c1 + t c2, the components and the opacity
    arity(3);
    const Color c1 = colour(a[0]), c2 = colour(a[1]);
    const float t = float(fraction(a[2], env, "mix's weight"));
    return Color{c1.r + t * (c2.r - c1.r), c1.g + t * (c2.g - c1.g), c1.b + t * (c2.b - c1.b), c1.a + t * (c2.a - c1.a)};
  }
  if (f == "palette") {  // palette(k): the k-th of the cycle, k whole, from 0, cycling
    if (a.size() != 1) throw SceneError(at, "palette takes 1 argument");
    const double k = number_argument(a[0], env);
    if (k != std::floor(k)) throw SceneError(a[0].at, "palette(k) takes a whole number k, this is " + std::to_string(k));
    constexpr long n = long(std::size(kPaletteCycle));
    const long i = ((long(k) % n) + n) % n;
    return named(kPaletteCycle[i], a[0].at);
  }
  const std::string guess = closest(f, {"hsv", "mix", "palette"});
  throw SceneError(at, "unknown colour function '" + f + "'" + (guess.empty() ? " (hsv, mix or palette)" : "; did you mean '" + guess + "'?"));
}

}  // namespace geofig::scene
