#include "scene/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "base/limits.h"
#include "geometry/angle_axis.h"
#include "geometry/motion_algebra.h"
#include "geometry/euler_vector.h"
#include "geometry/independence.h"
#include "geometry/quaternion.h"
#include "geometry/pose_interpolation.h"
#include "geometry/rotation.h"
#include "geometry/rotation_eigen.h"
#include "geometry/rotation_space.h"
#include "geometry/tolerance.h"
#include "geometry/twist_exponential.h"

namespace geofig::scene {

const std::vector<std::string>& builtin_functions() {
  static const std::vector<std::string> known{
      "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "abs", "exp", "log", "floor", "ceil", "round",
      "sign", "mod", "clamp", "min", "max", "if", "dot", "cross", "norm", "normalize", "rotation", "motion",
      "translation", "inverse", "transpose", "det", "euler_vector", "quaternion", "conj", "eigenvalues",
      "eigenvectors", "angle", "axis", "cylinder_point", "cone_point", "disc_point", "sphere_point", "slerp",
      "rotation2d", "screw_between", "decoupled_between", "exp_twist"};
  return known;
}

namespace {

// The values of a user function's parameters during a call.
using Locals = std::map<std::string, Value>;

class Evaluator {
 public:
  Evaluator(const std::string& s, const Environment& env, const Position& at, const Locals* locals = nullptr,
            int depth = 0)
      : s_(s), env_(env), at_(at), locals_(locals), depth_(depth) {}

  Value run() {
    if (s_.size() > base::kMaxExpressionLength) {
      fail("expression is longer than " + std::to_string(base::kMaxExpressionLength) + " characters", 0);
    }
    Value v = expression();
    skip();
    if (i_ < s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& message, size_t where) const {
    Position p = at_;
    if (p.line > 0) p.column += int(where);
    throw SceneError(p, message + (s_.size() > 1 ? " in " + base::quoted(s_) : ""));
  }
  [[noreturn]] void fail(const std::string& message) const { fail(message, i_); }

  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }

  double number_of(const Value& v, size_t where) const {
    if (auto* d = std::get_if<double>(&v)) return *d;
    fail(std::string("expected a number, found ") + type_name(v), where);
  }

  // Every operation's result is finite, or the expression is refused where
  // the operation stands: 1e308*10 and 2^5000 overflow, they are not drawn.
  Value finite(Value v, size_t at) const {
    bool ok = true;
    const Value in_space = embedded(v);
    if (auto* d = std::get_if<double>(&in_space)) ok = std::isfinite(*d);
    else if (auto* x = std::get_if<Vec3>(&in_space)) ok = x->allFinite();
    else if (auto* m = std::get_if<Mat3>(&in_space)) ok = m->allFinite();
    else if (auto* mo = std::get_if<Motion>(&in_space)) ok = mo->R.allFinite() && mo->o_prime.allFinite();
    else if (auto* q = std::get_if<Quaternion>(&in_space)) ok = q->allFinite();
    if (!ok) fail("the result is not a finite number (it overflows, or is undefined)", at);
    return v;
  }

  // M^-1 by a test of M's condition, not of its determinant, which depends
  // on M's scale: 1e-4 I is invertible, a matrix of condition 1e17 is not.
  Mat3 inverse_of(const Mat3& M, const char* what, size_t at) const {
    const auto inv = geometry::checked_inverse(M);
    if (!inv) fail(std::string(what) + ": " + inv.error().message, at);
    return Mat3(*inv);
  }

  // A comparison, < <= > >= == != of two numbers: 1 when it holds, 0 when
  // not, for if(c, a, b). Exact, as the numbers are: range's values are
  // whole, so k == 3 holds for k = 3. One comparison: a < b < c would read
  // as (a < b) < c, which is not what it says.
  Value expression() {
    Value v = sum();
    const size_t at = (skip(), i_);
    const auto op = comparison_operator();
    if (op.empty()) return v;
    const double a = number_of(v, at);
    const size_t b_at = (skip(), i_);
    const double b = number_of(sum(), b_at);
    if (!comparison_operator().empty()) fail("comparisons do not chain; a < b < c is if(a < b, b < c, 0)");
    const bool holds = op == "<" ? a < b : op == "<=" ? a <= b : op == ">" ? a > b : op == ">=" ? a >= b : op == "==" ? a == b : a != b;
    return holds ? 1.0 : 0.0;
  }

  // The comparison operator at the cursor, consumed; empty when there is none.
  std::string comparison_operator() {
    skip();
    for (const char* op : {"<=", ">=", "==", "!=", "<", ">"}) {
      const size_t n = std::char_traits<char>::length(op);
      if (s_.compare(i_, n, op) == 0) {
        i_ += n;
        return op;
      }
    }
    return "";
  }

  // if(c, a, b): a where c is not 0, else b. Only the branch taken is
  // evaluated, so if(k == 0, 0, 1 / k) holds for k = 0; the other is passed
  // over to its comma or closing parenthesis.
  Value conditional(size_t at) {
    const size_t c_at = (skip(), i_);
    const bool take_first = number_of(expression(), c_at) != 0.0;
    const auto next = [&](char c) {
      if (!eat(c)) fail("if takes 3 arguments: if(condition, value where it holds, value where not)", at);
    };
    next(',');
    Value v;
    if (take_first) {
      v = expression();
      next(',');
      pass_over_argument(at);
    } else {
      pass_over_argument(at);
      next(',');
      v = expression();
    }
    next(')');
    return v;
  }

  void pass_over_argument(size_t at) {
    int depth = 0;
    for (; i_ < s_.size(); ++i_) {
      const char c = s_[i_];
      if (depth == 0 && (c == ',' || c == ')')) return;
      depth += (c == '(' || c == '[') - (c == ')' || c == ']');
    }
    fail("if takes 3 arguments: if(condition, value where it holds, value where not)", at);
  }

  Value sum() {
    Value v = term();
    for (;;) {
      const size_t at = (skip(), i_);
      if (eat('+')) v = finite(add(v, term(), +1, at), at);
      else if (eat('-')) v = finite(add(v, term(), -1, at), at);
      else return v;
    }
  }

  Value add(const Value& a_given, const Value& b_given, double sign, size_t at) const {
    const auto [a, b, plane] = in_common_space(a_given, b_given);
    const bool addable = a.index() <= 2 || std::holds_alternative<Quaternion>(a);
    if (a.index() != b.index() || !addable) {
      fail(std::string("cannot add ") + type_name(b_given) + " to " + type_name(a_given), at);
    }
    if (plane) return in_plane(add(a, b, sign, at));
    if (auto* x = std::get_if<double>(&a)) return *x + sign * std::get<double>(b);
    if (auto* x = std::get_if<Vec3>(&a)) return Vec3(*x + sign * std::get<Vec3>(b));
    if (auto* q = std::get_if<Quaternion>(&a)) return Quaternion(*q + sign * std::get<Quaternion>(b));
    return Mat3(std::get<Mat3>(a) + sign * std::get<Mat3>(b));
  }

  // Two operands as values of one space: both of the plane, computed as
  // their embeddings in z = 0 and brought back (plane = true), or one of
  // space, the other embedded (a plane vector is (x, y, 0), eq. 4.10's R is
  // the rotation about ez). The embedding is exact, so the plane's results
  // are the plane's own arithmetic, digit for digit.
  struct CommonSpace {
    Value a, b;
    bool plane;
  };
  static CommonSpace in_common_space(const Value& a, const Value& b) {
    const int dim = std::max(dimension_of_value(a), dimension_of_value(b));
    return {embedded(a), embedded(b), dim == 2};
  }

  Value term() {
    Value v = unary();
    for (;;) {
      const size_t at = (skip(), i_);
      if (eat('*')) v = finite(multiply(v, unary(), at), at);
      else if (eat('%')) {
        const double a = number_of(v, at);
        v = remainder_of(a, number_of(unary(), at), at);
      }
      else if (eat('/')) {
        const Value d = unary();
        const double den = number_of(d, at);
        if (den == 0.0) fail("division by zero", at);
        if (auto* x = std::get_if<double>(&v)) v = *x / den;
        else if (auto* u = std::get_if<Vec3>(&v)) v = Vec3(*u / den);
        else if (auto* u2 = std::get_if<Vec2>(&v)) v = Vec2(*u2 / den);
        else if (auto* m2 = std::get_if<Mat2>(&v)) v = Mat2(*m2 / den);
        else if (auto* m = std::get_if<Mat3>(&v)) v = Mat3(*m / den);
        else if (auto* q = std::get_if<Quaternion>(&v)) v = Quaternion(*q / den);
        else fail(std::string("cannot divide ") + type_name(v), at);
        v = finite(v, at);
      } else {
        return v;
      }
    }
  }

  // a % b and mod(a, b): a - b floor(a / b), the sign of b, so that k % 3
  // cycles 0, 1, 2 for negative k too (C's fmod keeps the sign of a).
  double remainder_of(double a, double b, size_t at) const {
    if (b == 0.0) fail("remainder of a division by zero", at);
    const double r = a - b * std::floor(a / b);
    return r == b ? 0.0 : r;  // a tiny negative a rounds up to b
  }

  Value multiply(const Value& a_given, const Value& b_given, size_t at) const {
    const auto [a, b, plane] = in_common_space(a_given, b_given);
    const std::optional<Value> v = product(a, b);
    if (!v) fail(std::string("cannot multiply ") + type_name(a_given) + " by " + type_name(b_given) + " (use dot or cross for vectors)", at);
    return plane ? in_plane(*v) : *v;
  }

  // a b of two values of space (or numbers, quaternions); none where they do not multiply.
  static std::optional<Value> product(const Value& a, const Value& b) {
    const double* x = std::get_if<double>(&a);
    const double* y = std::get_if<double>(&b);
    if (x && y) return *x * *y;
    if (x && std::holds_alternative<Vec3>(b)) return Vec3(*x * std::get<Vec3>(b));
    if (y && std::holds_alternative<Vec3>(a)) return Vec3(*y * std::get<Vec3>(a));
    if (x && std::holds_alternative<Mat3>(b)) return Mat3(*x * std::get<Mat3>(b));
    if (y && std::holds_alternative<Mat3>(a)) return Mat3(*y * std::get<Mat3>(a));
    if (std::holds_alternative<Mat3>(a) && std::holds_alternative<Vec3>(b)) return Vec3(std::get<Mat3>(a) * std::get<Vec3>(b));
    if (std::holds_alternative<Mat3>(a) && std::holds_alternative<Mat3>(b)) return Mat3(std::get<Mat3>(a) * std::get<Mat3>(b));
    // Quaternions: s q, and the product q p of eq. 7.112-7.114, R(q p) = R(q) R(p).
    if (x && std::holds_alternative<Quaternion>(b)) return Quaternion(*x * std::get<Quaternion>(b));
    if (y && std::holds_alternative<Quaternion>(a)) return Quaternion(*y * std::get<Quaternion>(a));
    if (std::holds_alternative<Quaternion>(a) && std::holds_alternative<Quaternion>(b)) {
      return geometry::quaternion_product(std::get<Quaternion>(a), std::get<Quaternion>(b));
    }
    // Motions: m2 * m1 is m2 after m1; m * x moves the point x (eq. 4.7).
    if (auto* m = std::get_if<Motion>(&a)) {
      if (auto* m1 = std::get_if<Motion>(&b)) return geometry::compose(*m, *m1);
      if (auto* point = std::get_if<Vec3>(&b)) return Vec3(geometry::alibi(*m, *point));
    }
    return std::nullopt;
  }

  // Every level of nesting — a parenthesis, a bracket, a call, a sign, an
  // exponent — passes through unary(), so counting here bounds the recursion.
  struct Nesting {
    explicit Nesting(Evaluator& e) : e_(e) {
      if (++e_.depth_ > base::kMaxExpressionDepth) {
        e_.fail("expression nested deeper than " + std::to_string(base::kMaxExpressionDepth));
      }
    }
    ~Nesting() { --e_.depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    Evaluator& e_;
  };

  Value unary() {
    const Nesting nesting(*this);
    const size_t at = (skip(), i_);
    if (eat('-')) {
      const Value v = unary();
      return multiply(-1.0, v, at);
    }
    if (eat('+')) return unary();
    return power();
  }

  Value power() {
    Value given = postfix();
    const size_t at = (skip(), i_);
    if (eat('^')) {
      const size_t eat_at = (skip(), i_);
      const double e = number_of(unary(), eat_at);
      // A plane matrix or motion: the power of its embedding, brought back
      // (a plane motion's screw axis is parallel to ez, § 29-31: m^t keeps z = 0).
      if (dimension_of_value(given) == 2) return in_plane(power_of(embedded(given), e, at, eat_at));
      return power_of(given, e, at, eat_at);
    }
    return given;
  }

  Value power_of(const Value& base, double e, size_t at, size_t eat_at) const {
    // m^k: k times m (k whole, negative: the inverse); m^t for real t: the
    // screw along m's axis of motion (§ 29-31), t -> m^t x a helix.
    if (auto* m = std::get_if<Motion>(&base)) {
      if (std::abs(e) > double(base::kMaxLoopValues) * 1e3) fail("the power of a motion is too large", eat_at);
      if (e == std::floor(e)) return finite(geometry::power(*m, long(e)), at);
      return finite(geometry::screw_power(*m, e), at);
    }
    if (auto* R = std::get_if<Mat3>(&base)) {
      if (e != std::floor(e) || std::abs(e) > 1e6) fail("a matrix takes whole powers (up to a million)", eat_at);
      Mat3 b = *R;
      if (e < 0) b = inverse_of(b, "a negative power", at);
      Mat3 p = Mat3::Identity();
      for (long n = long(std::abs(e)); n > 0; n >>= 1) {
        if (n & 1) p = p * b;
        b = (b * b).eval();
      }
      return finite(p, at);
    }
    return finite(std::pow(number_of(base, at), e), at);
  }

  std::string identifier() {
    skip();
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '\'')) ++i_;
    return s_.substr(start, i_ - start);
  }

  Value postfix() {
    Value v = components(primary());
    // a unit: `30 deg`
    skip();
    if (s_.compare(i_, 3, "deg") == 0 && (i_ + 3 == s_.size() || !std::isalnum(static_cast<unsigned char>(s_[i_ + 3])))) {
      const size_t at = i_;
      i_ += 3;
      return number_of(v, at) * std::numbers::pi / 180.0;
    }
    return v;
  }

  Value primary() {
    skip();
    const size_t at = i_;
    if (i_ >= s_.size()) fail("expected a value");
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      char* end = nullptr;
      const double d = std::strtod(s_.c_str() + i_, &end);
      if (end == s_.c_str() + i_) fail("not a number");
      i_ = size_t(end - s_.c_str());
      if (!std::isfinite(d)) fail("the number is not finite", at);
      return d;
    }
    if (eat('(')) {
      Value v = expression();
      expect(')');
      return v;
    }
    if (eat('[')) {
      std::vector<Value> elements;
      std::vector<size_t> where;
      do {
        where.push_back((skip(), i_));
        elements.push_back(expression());
      } while (eat(','));
      expect(']');
      // [[a, b, c], [d, e, f], [g, h, i]]: a matrix, row by row; [[a, b], [c, d]] one of the plane
      if (const int dim = dimension_of_value(elements[0]); dim > 0) return matrix_literal(elements, where, dim, at);
      std::vector<double> xs;
      for (size_t k = 0; k < elements.size(); ++k) xs.push_back(number_of(elements[k], where[k]));
      if (xs.size() == 2) return Vec2(xs[0], xs[1]);  // a vector of the plane (§ 3-4)
      if (xs.size() != 3) fail("a vector has 2 or 3 coordinates, this one has " + std::to_string(xs.size()), at);
      return Vec3(xs[0], xs[1], xs[2]);
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::string name = identifier();
      if (name == "if" && eat('(')) return conditional(at);
      if (eat('(')) return finite(call(name, at), at);
      return path(name, at);
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  // A square matrix from its rows, all vectors of one dimension, as many as
  // they have coordinates: two of the plane, or three of space.
  Value matrix_literal(const std::vector<Value>& rows, const std::vector<size_t>& where, int dim, size_t at) const {
    const char* shape = "a matrix is square: two rows of two numbers, or three rows of three";
    if (int(rows.size()) != dim) fail(shape, at);
    Mat3 M = Mat3::Identity();
    for (size_t row = 0; row < rows.size(); ++row) {
      const int row_dim = dimension_of_value(rows[row]);
      if (row_dim == 0 || rows[row].index() != rows[0].index()) {
        fail(row_dim == 0 ? "every row of a matrix is a vector" : shape, where[row]);
      }
      M.row(Eigen::Index(row)) = std::get<Vec3>(embedded(rows[row])).transpose();
    }
    if (dim == 2) return in_plane(M);
    return M;
  }

  Value path(const std::string& name, size_t at) {
    if (locals_) {
      if (auto l = locals_->find(name); l != locals_->end()) return l->second;
    }
    if (name == "pi") return std::numbers::pi;
    if (name == "origin") return Vec3(Vec3::Zero());
    if (name == "ex") return Vec3(Vec3::UnitX());
    if (name == "ey") return Vec3(Vec3::UnitY());
    if (name == "ez") return Vec3(Vec3::UnitZ());
    if (auto p = env_.params.find(name); p != env_.params.end()) return p->second;
    auto o = env_.objects.find(name);
    if (o == env_.objects.end()) {
      // The scene's own names first: of two as close, `ph` is rather the
      // parameter phi than pi, and `j` the loop variable k.
      std::vector<std::string> known;
      if (locals_) for (const auto& [k, v] : *locals_) known.push_back(k);
      for (const auto& [k, v] : env_.params) known.push_back(k);
      for (const auto& [k, v] : env_.objects) known.push_back(k);
      for (const char* builtin : {"pi", "origin", "ex", "ey", "ez"}) known.emplace_back(builtin);
      const std::string guess = closest(name, known);
      fail("'" + name + "' is not defined" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"), at);
    }
    const Record& r = o->second;
    Value v;
    const size_t dot = (skip(), i_);
    bool have_field = false;
    if (eat('.')) {
      const size_t fat = i_;
      const std::string field = identifier();
      if (const Value* f = r.field(field)) {
        v = *f;
        have_field = true;
      } else if (r.main.empty() || (field != "x" && field != "y" && field != "z")) {
        std::vector<std::string> names;
        for (const auto& [k, x] : r.fields) names.push_back(k);
        const std::string guess = closest(field, names);
        fail(name + " (" + r.kind + ") has no field '" + field + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"), fat);
      } else {
        i_ = dot;  // a component of the main value: read below
      }
    }
    if (!have_field && r.kind == "motion") {  // a motion's name stands for the motion itself
      if (auto* R = std::get_if<Mat2>(r.field("R"))) return PlaneMotion{*R, std::get<Vec2>(*r.field("o_prime"))};
      return Motion{std::get<Mat3>(*r.field("R")), std::get<Vec3>(*r.field("o_prime"))};
    }
    if (!have_field) {
      if (r.main.empty()) fail("'" + name + "' is " + r.kind + "; name one of its fields, e.g. " + name + "." + r.fields.front().first, at);
      v = *r.field(r.main);
    }
    return v;
  }

  // Components of a vector, after a name or any other value: x_in_F.x, F.b1.y, (x - o).y,
  // cross(u, v).z; and elements by index from 0: v[1], q[0] (q1, the scalar
  // part), M[0] (the first row), M[0, 1] (row 0, column 1).
  Value components(Value v) {
    while (true) {
      const size_t here = (skip(), i_);
      if (eat('[')) {
        v = element(v, here);
        continue;
      }
      if (!eat('.')) break;
      const std::string c = identifier();
      if (const auto* flat = std::get_if<Vec2>(&v)) {
        if (c != "x" && c != "y") fail("a 2D vector has components x and y", here);
        v = (*flat)(c == "x" ? 0 : 1);
        continue;
      }
      const auto* vec = std::get_if<Vec3>(&v);
      if (!vec || (c != "x" && c != "y" && c != "z")) fail("only a vector has components x, y and z", here);
      v = (*vec)(c == "x" ? 0 : c == "y" ? 1 : 2);
    }
    return v;
  }

  // After the '[' of v[i] or M[i, j].
  Value element(const Value& given, size_t at) {
    // A plane vector or matrix indexes as its embedding does, within its 2 rows and columns.
    const int dim = dimension_of_value(given);
    const Value v = embedded(given);
    const Vec3* x = std::get_if<Vec3>(&v);
    const Mat3* M = std::get_if<Mat3>(&v);
    const Quaternion* q = std::get_if<Quaternion>(&v);
    if (!x && !M && !q) fail(std::string("only a vector, a quaternion or a matrix has elements; this is ") + type_name(given), at);
    const int count = q ? 4 : dim;
    const int i = index(count);
    if (M && eat(',')) {
      const int j = index(count);
      expect(']');
      return (*M)(i, j);
    }
    expect(']');
    if (M) return dim == 2 ? Value(in_plane(Vec3(M->row(i).transpose()))) : Value(Vec3(M->row(i).transpose()));
    return x ? (*x)(i) : (*q)(i);
  }

  // An index from 0 to count - 1, whole.
  int index(int count) {
    const size_t at = (skip(), i_);
    const double k = number_of(expression(), at);
    if (!(k >= 0 && k < count && k == std::floor(k))) {
      fail("an index is a whole number from 0 to " + std::to_string(count - 1) + ", this is " + std::to_string(k), at);
    }
    return int(k);
  }

  // A built-in function of plane values: computed on their embeddings in
  // z = 0. Where all its vectors, matrices and motions are of the plane and
  // the function maps the plane to itself (an inverse, a normalised vector,
  // a motion), the result is brought back into the plane; the others give
  // what they give in space (axis(R) of a plane rotation is ez). The cross
  // product of two plane vectors is the number a1 b2 - a2 b1, the z of
  // theirs in space: the signed area of the parallelogram they span.
  Value call(const std::string& f, size_t at) {
    std::vector<Value> args;
    if (!eat(')')) {
      do args.push_back(expression());
      while (eat(','));
      expect(')');
    }
    if (auto u = env_.functions.find(f); u != env_.functions.end()) return call_user(u->second, f, args, at);
    int dim = 0;
    for (Value& a : args) {
      dim = std::max(dim, dimension_of_value(a));
      a = embedded(a);
    }
    const Value v = call_builtin(f, args, at);
    if (dim != 2) return v;
    if (f == "cross") return std::get<Vec3>(v).z();
    static const std::vector<std::string> plane_to_plane{"normalize", "inverse", "transpose", "motion", "translation",
                                                          "slerp", "screw_between", "decoupled_between"};
    if (std::find(plane_to_plane.begin(), plane_to_plane.end(), f) != plane_to_plane.end()) return in_plane(v);
    return v;
  }

  Value call_builtin(const std::string& f, std::vector<Value>& args, size_t at) {
    auto num = [&](size_t k) { return number_of(args[k], at); };
    auto vec = [&](size_t k) -> Vec3 {
      if (auto* v = std::get_if<Vec3>(&args[k])) return *v;
      fail(f + " needs a vector, found " + type_name(args[k]), at);
    };
    auto arity = [&](size_t n) {
      if (args.size() != n) fail(f + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s"), at);
    };
    static const std::map<std::string, double (*)(double)> unary = {
        {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
        {"tan", [](double x) { return std::tan(x); }},   {"asin", [](double x) { return std::asin(x); }},
        {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }},
        {"sqrt", [](double x) { return std::sqrt(x); }}, {"abs", [](double x) { return std::abs(x); }},
        {"exp", [](double x) { return std::exp(x); }},   {"log", [](double x) { return std::log(x); }},
        {"floor", [](double x) { return std::floor(x); }}, {"ceil", [](double x) { return std::ceil(x); }},
        {"round", [](double x) { return std::round(x); }},  // halves away from zero: round(2.5) = 3, round(-2.5) = -3
        {"sign", [](double x) { return double((x > 0) - (x < 0)); }},
    };
    if (auto u = unary.find(f); u != unary.end()) {
      arity(1);
      const double r = u->second(num(0));
      if (!std::isfinite(r)) fail(f + " of " + std::to_string(num(0)) + " is not a finite number", at);
      return r;
    }
    if (f == "atan2") { arity(2); return std::atan2(num(0), num(1)); }
    if (f == "min") { arity(2); return std::min(num(0), num(1)); }
    if (f == "max") { arity(2); return std::max(num(0), num(1)); }
    if (f == "mod") { arity(2); return remainder_of(num(0), num(1), at); }
    if (f == "clamp") {  // clamp(x, lo, hi): x kept within [lo, hi]
      arity(3);
      if (!(num(1) <= num(2))) fail("clamp(x, lo, hi) needs lo <= hi", at);
      return std::clamp(num(0), num(1), num(2));
    }
    if (f == "dot") { arity(2); return vec(0).dot(vec(1)); }
    if (f == "cross") { arity(2); return Vec3(vec(0).cross(vec(1))); }
    auto quat = [&](size_t k) -> Quaternion {
      if (auto* q = std::get_if<Quaternion>(&args[k])) return *q;
      fail(f + " needs a quaternion, found " + type_name(args[k]), at);
    };
    // A quaternion that stands for a rotation: of norm 1 (eq. 7.53) within
    // the tolerance of a typed rotation, then normalised.
    auto unit_quat = [&](size_t k) -> Quaternion {
      const Quaternion q = quat(k);
      if (std::abs(q.stableNorm() - 1.0) > geometry::kRotationTolerance) {
        fail(f + " needs a unit quaternion (eq. 7.53); this one has norm " + std::to_string(q.stableNorm()), at);
      }
      return q.stableNormalized();
    };
    // stableNorm: [1e200, 0, 0] has norm 1e200, not an overflowed square root.
    if (f == "norm") {
      arity(1);
      if (auto* q = std::get_if<Quaternion>(&args[0])) return q->stableNorm();
      return vec(0).stableNorm();
    }
    if (f == "conj") { arity(1); return geometry::quaternion_conjugate(quat(0)); }  // q^-1 of a unit q
    if (f == "quaternion") {
      // quaternion(R): eq. 7.69, q1 >= 0 (§ 35); quaternion(s, v): [s, v] as
      // written, e.g. p(x) = [0, x] of eq. 7.115.
      if (args.size() == 2) {
        const double s = num(0);
        const Vec3 v = vec(1);
        return Quaternion(s, v.x(), v.y(), v.z());
      }
      arity(1);
      const Mat3* M = std::get_if<Mat3>(&args[0]);
      if (!M) fail("quaternion takes a rotation matrix, or a scalar part and a vector part; found " + std::string(type_name(args[0])), at);
      const auto R = geometry::check_rotation(*M);
      if (!R) fail("quaternion needs a rotation: " + R.error().message, at);
      return geometry::quaternion_from_rotation(*R);
    }
    if (f == "normalize") {
      arity(1);
      if (vec(0).stableNorm() < geometry::kZeroLength) fail("normalize of the zero vector", at);
      return Vec3(vec(0).stableNormalized());
    }
    auto mat = [&](size_t k) -> Mat3 {
      if (auto* m = std::get_if<Mat3>(&args[k])) return *m;
      fail(f + " needs a matrix, found " + type_name(args[k]), at);
    };
    if (f == "rotation" && args.size() == 1) {  // R(q), eq. 7.62: q and -q give the same R
      return Mat3(geometry::rotation_from_quaternion(unit_quat(0)));
    }
    if (f == "rotation") {  // about an axis by an angle: eq. 7.17 / 7.25
      arity(2);
      const auto axis = geometry::unit_axis(vec(0));
      if (!axis) fail(axis.error().message, at);
      return Mat3(geometry::rotation_from_angle_axis({num(1), *axis}));
    }
    if (f == "motion") {  // motion(R, o'): x -> R x + o' (eq. 4.7); R must be a rotation
      arity(2);
      const auto m = geometry::make_motion(mat(0), vec(1));
      if (!m) fail(m.error().message, at);
      return *m;
    }
    if (f == "translation") { arity(1); return Motion{Mat3::Identity(), vec(0)}; }  // x -> x + v: R = I in eq. 4.7
    if (f == "inverse") {
      arity(1);
      if (auto* m = std::get_if<Motion>(&args[0])) return geometry::inverse(*m);  // eq. 4.5, 4.12
      return inverse_of(mat(0), "inverse", at);
    }
    // A rotation's parameters and its point in the diagrams of the rotation space (Fig. 7.2).
    auto rotation_arg = [&](size_t k) -> Mat3 {
      const auto R = geometry::check_rotation(mat(k));
      if (!R) fail(f + " needs a rotation: " + R.error().message, at);
      return *R;
    };
    if (f == "euler_vector") { arity(1); return Vec3(geometry::log_rotation(rotation_arg(0))); }  // theta v, eq. 7.51
    if (f == "angle") { arity(1); return geometry::rotation_angle(rotation_arg(0)); }
    if (f == "axis") {
      arity(1);
      const auto v = geometry::rotation_axis(rotation_arg(0));
      if (!v) fail("the identity has no axis", at);
      return *v;
    }
    static const std::map<std::string, geometry::RotationDiagram> diagrams = {
        {"cylinder_point", geometry::RotationDiagram::cylinder}, {"cone_point", geometry::RotationDiagram::cone},
        {"disc_point", geometry::RotationDiagram::disc}, {"sphere_point", geometry::RotationDiagram::sphere}};
    if (f == "sphere_point" && args.size() == 1 && std::holds_alternative<Quaternion>(args[0])) {
      // The point of q itself on the sphere of Fig. 7.2, (q2, q3, q1), its
      // sign kept: q and -q are antipodes, one rotation (the double cover).
      const Quaternion q = unit_quat(0);
      if (std::abs(q(3)) > 1e-9) fail("sphere_point: the sphere of Fig. 7.2 shows quaternions with q4 = 0 (axes in the xy plane)", at);
      return Vec3(Vec3(q(1), q(2), q(0)).normalized());
    }
    if (auto d = diagrams.find(f); d != diagrams.end()) {
      arity(1);
      const Mat3 R = rotation_arg(0);
      const auto pairs = geometry::angle_axis_from_rotation(R);
      geometry::AngleAxis aa = pairs.identity ? geometry::AngleAxis{0.0, Vec3::UnitX()} : pairs.pairs[0];
      if (std::abs(aa.axis.z()) > 1e-9) fail(f + ": the diagrams of Fig. 7.2 show rotations about axes in the xy plane", at);
      aa.axis.z() = 0;
      aa.axis.normalize();
      return Vec3(geometry::diagram_point(d->second, aa));
    }
    if (f == "slerp") {  // slerp(R0, R1, t): constant angular speed along the shorter arc of the quaternion sphere
      arity(3);
      const Mat3 R0 = rotation_arg(0), R1 = rotation_arg(1);
      return Mat3(geometry::rotation_from_quaternion(
          geometry::slerp(geometry::quaternion_from_rotation(R0), geometry::quaternion_from_rotation(R1), num(2))));
    }
    auto motion_arg = [&](size_t k) -> Motion {
      if (auto* m = std::get_if<Motion>(&args[k])) return *m;
      fail(f + " needs a motion, found " + type_name(args[k]), at);
    };
    if (f == "screw_between") {  // T0 exp(t log(T0^-1 T1)): along the screw from T0 (t = 0) to T1 (t = 1)
      arity(3);
      return geometry::interpolate_along_screw(motion_arg(0), motion_arg(1), num(2));
    }
    if (f == "decoupled_between") {  // slerp of the rotations, the origin on the straight line
      arity(3);
      return geometry::interpolate_decoupled(motion_arg(0), motion_arg(1), num(2));
    }
    if (f == "exp_twist") {  // exp_twist(omega, v): the motion of following the twist (omega, v) for unit time
      arity(2);
      return geometry::exp_twist({vec(0), vec(1)});
    }
    if (f == "rotation2d") { arity(1); return Mat2(geometry::rotation_2d(num(0))); }  // eq. 4.10, a 2x2 matrix
    if (f == "eigenvalues") {
      // Rows (Re, Im, 0) of lambda1 = 1, lambda2,3 = cos(theta) +- i sin(theta) (§ 5.1.2).
      arity(1);
      const auto lambda = geometry::rotation_eigenvalues(rotation_arg(0));
      Mat3 E = Mat3::Zero();
      for (int k = 0; k < 3; ++k) E.row(k) << lambda[size_t(k)].real(), lambda[size_t(k)].imag(), 0.0;
      return E;
    }
    if (f == "eigenvectors") {
      // Rows v, a, b: R v = v, and a + i b, a - i b belong to lambda2, lambda3 (§ 5.1.3).
      arity(1);
      const auto e = geometry::rotation_eigenvectors(rotation_arg(0));
      if (!e) fail("eigenvectors: " + e.error().message, at);
      Mat3 E;
      E.row(0) = e->v.transpose();
      E.row(1) = e->a.transpose();
      E.row(2) = e->b.transpose();
      return E;
    }
    if (f == "transpose") { arity(1); return Mat3(mat(0).transpose()); }
    if (f == "det") { arity(1); return mat(0).determinant(); }
    std::vector<std::string> known = builtin_functions();
    for (const auto& [name, fn] : env_.functions) known.push_back(name);
    const std::string guess = closest(f, known);
    fail("unknown function '" + f + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"), at);
  }

  // f(a, b) of the scene's own: its body evaluated with the parameters
  // bound. A call nests as a parenthesis does, so a function that calls
  // itself stops at the depth limit rather than overflowing the stack.
  Value call_user(const UserFunction& fn, const std::string& f, const std::vector<Value>& args, size_t at) {
    if (args.size() != fn.params.size()) {
      fail(f + " takes " + std::to_string(fn.params.size()) + " argument" + (fn.params.size() == 1 ? "" : "s"), at);
    }
    const Nesting nesting(*this);
    Locals bound;
    for (size_t k = 0; k < args.size(); ++k) bound[fn.params[k]] = args[k];
    return Evaluator(fn.body, env_, fn.at, &bound, depth_).run();
  }

  const std::string& s_;
  const Environment& env_;
  const Position& at_;
  const Locals* locals_;
  size_t i_ = 0;
  int depth_;
};

}  // namespace

Value evaluate(const std::string& text, const Environment& env, const Position& at) {
  return Evaluator(text, env, at).run();
}

}  // namespace geofig::scene
