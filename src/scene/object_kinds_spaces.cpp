// The `let:` kinds of the affine spaces: numbers, points and vectors, bases
// and their duals, frames, coordinates in a frame, linear functions, changes
// of frame, the ruler constructions (along, intersection) and the solution
// space of a linear system.
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "geometry/affine_space.h"
#include "geometry/dual_basis.h"
#include "geometry/independence.h"
#include "geometry/line_intersection.h"
#include "geometry/tolerance.h"
#include "scene/object_kind.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;

// The determinant of a basis, for its record: refused with the reason where
// it is beyond a double although the basis is fine (vectors of length 1e160
// give 1e480; 1e-160 gives 1e-480, which would read as a dependent 0). Its
// size comes from the logarithms of the LU factors, which do not overflow.
double determinant_of(const Reader& r, const YAML::Node& n, const g::MatX& m, const char* what) {
  const double det = m.determinant();
  if (std::isfinite(det) && det != 0.0 && std::abs(det) >= std::numeric_limits<double>::min()) return det;
  const Eigen::PartialPivLU<g::MatX> lu(m);
  double log10_det = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) log10_det += std::log10(std::abs(lu.matrixLU()(i, i)));
  r.fail(n, std::string("the determinant of ") + what + ", about 1e" + std::to_string(long(std::floor(log10_det))) +
                ", is beyond the range of a number (1e-308 to 1e308); scale its vectors");
}

// Coordinates in a space of `dim` dimensions as the value of that space: a
// plane's vectors stay 2D in the records that show them (§ 3).
Value in_dimension(const g::VecX& x, int dim) {
  if (dim == 2) return Vec2(x(0), x(1));
  return Vec3(x(0), x(1), x(2));
}

// A basis from its vectors; 2D bases are checked in the plane.

Record make_basis(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence() || (n.size() != 2 && n.size() != 3)) r.fail(n, "a basis is a list of 2 or 3 vectors");
  Record b;
  b.kind = "basis";
  const int dim = int(n.size());
  g::MatX m(dim, dim);
  for (int i = 0; i < dim; ++i) {
    const Vec3 v = r.vector(n[size_t(i)]);
    if (dim == 2 && v.z() != 0.0) r.fail(n[size_t(i)], "a basis of two vectors lies in the plane z = 0");
    m.col(i) = v.head(dim);
    b.set("b" + std::to_string(i + 1), in_dimension(m.col(i), dim));
  }
  if (auto ok = g::check_basis(m, "the basis"); !ok) r.fail(n, ok.error().message);
  b.set("dimension", double(dim));
  b.set("determinant", determinant_of(r, n, m, "the basis"));
  return b;
}

// A record whose bare name stands for one vector (2D or 3D).
Record vector_record(const char* kind, const Value& v) {
  Record rec;
  rec.kind = kind;
  rec.main = "value";
  rec.set("value", v);
  return rec;
}

// A frame's origin and basis in its own dimension.
g::AffineFrame affine_frame(const Record& f) {
  const int dim = dimension_of(f);
  return {vector_field(f, "origin").head(dim), basis_matrix(f).topRows(dim)};
}

Definition number_object(const Reader& r, const YAML::Node& a) { return r.number(a); }

Definition point_object(const Reader& r, const YAML::Node& a) { return vector_record("point", r.plane_or_space_vector(a)); }

Definition vector_object(const Reader& r, const YAML::Node& a) { return vector_record("vector", r.plane_or_space_vector(a)); }

Definition basis_object(const Reader& r, const YAML::Node& a) { return make_basis(r, a); }

Definition dual_of_object(const Reader& r, const YAML::Node& a) {
  const Record& b = object_of(r, a, "basis");
  const int dim = dimension_of(b);
  const g::MatX square = basis_matrix(b).topRows(dim);
  auto dual = g::dual_basis(square);  // eq. 2.79
  if (!dual) r.fail(a, dual.error().message);
  Record rec;
  rec.kind = "dual basis";
  for (int i = 0; i < dim; ++i) rec.set("b" + std::to_string(i + 1), in_dimension(dual->col(i), dim));
  rec.set("dimension", double(dim));
  rec.set("determinant", determinant_of(r, a, *dual, "the dual basis"));
  return rec;
}

Definition frame_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"origin", "basis"}, "frame");
  if (!a["origin"] || !a["basis"]) r.fail(a, "a frame needs its origin and its basis");
  Record rec = a["basis"].IsScalar() ? object_of(r, a["basis"], "basis") : make_basis(r, a["basis"]);
  rec.kind = "frame";
  rec.main = "origin";
  const Vec3 origin = r.vector(a["origin"]);
  if (dimension_of(rec) == 2 && origin.z() != 0.0) {
    r.fail(a["origin"], "a frame of two vectors lies in the plane z = 0, its origin too");
  }
  rec.fields.insert(rec.fields.begin(), {"origin", in_dimension(origin, dimension_of(rec))});
  return rec;
}

Definition coordinates_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"of", "in"}, "coordinates");
  if (!a["of"] || !a["in"]) r.fail(a, "coordinates needs a point (of) and a frame (in)");
  const Record& f = object_of(r, a["in"], "frame");
  const int dim = dimension_of(f);
  const Vec3 x = r.vector(a["of"]);
  if (dim == 2 && x.z() != 0.0) r.fail(a["of"], "the point is off the plane z = 0 of the two-vector frame: it has no coordinates in it");
  return vector_record("coordinates", in_dimension(g::coordinates_in(affine_frame(f), x.head(dim)), dim));  // eq. 3.15
}

// h in L* by its coordinates h_beta* in the dual basis of beta (§ 10): as a
// vector of the standard dual, h = h1 b1* + h2 b2* + h3 b3* (eq. 2.59), so
// that h(x) = h_beta*^T x_beta (eq. 2.64) is dot(h, x) in any expression,
// and its coordinates in the dual of another basis gamma are h(gamma_i),
// [dot(h, gamma.b1), ...] (eq. 2.69-2.70).
Definition linear_function_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"coordinates", "in"}, "linear_function");
  if (!a["coordinates"] || !a["in"]) r.fail(a, "a linear function needs its coordinates and the basis whose dual they are in");
  const Record& b = object_of(r, a["in"], "basis");
  const int dim = dimension_of(b);
  auto dual = g::dual_basis(basis_matrix(b).topRows(dim));  // eq. 2.79
  if (!dual) r.fail(a["in"], dual.error().message);
  const Vec3 h = r.vector(a["coordinates"]);
  if (dim == 2 && h.z() != 0) r.fail(a["coordinates"], "the dual of a plane basis has two coordinates");
  Record rec;
  rec.kind = "linear function";
  rec.main = "covector";
  rec.set("covector", in_dimension(*dual * h.head(dim), dim));
  rec.set("coordinates", in_dimension(h, dim));
  return rec;
}

// x_beta = A x'_beta' + o'_beta (eq. 3.19), from the frame `from` (o', beta') to `to` (o, beta)
Definition change_of_frame_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"from", "to"}, "change_of_frame");
  if (!a["from"] || !a["to"]) r.fail(a, "change_of_frame needs the frame it maps from and the one it maps to");
  const Record& from = object_of(r, a["from"], "frame");
  const Record& to = object_of(r, a["to"], "frame");
  const int dim = dimension_of(to);
  if (dimension_of(from) != dim) r.fail(a, "the two frames have different dimensions");
  const g::AffineChange c = g::affine_change(affine_frame(from), affine_frame(to));
  Record rec;
  rec.kind = "change of frame";
  if (dim == 2) rec.set("A", Mat2(c.A));
  else rec.set("A", Mat3(c.A));
  rec.set("o_prime", in_dimension(c.o_prime_in_beta, dim));
  return rec;
}

// The point a ruler's mark gives (§ 3.1): from u towards v at a distance (Fig. 3.1(b)).
Definition along_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"from", "toward", "distance"}, "along");
  if (!a["from"] || !a["toward"] || !a["distance"]) r.fail(a, "along needs from, toward and distance");
  const Value from = r.plane_or_space_vector(a["from"]), toward = r.plane_or_space_vector(a["toward"]);
  const Vec3 u = std::get<Vec3>(embedded(from)), v = std::get<Vec3>(embedded(toward));
  if ((v - u).norm() < geometry::kZeroLength) r.fail(a["toward"], "from and toward are the same point: no line to align with");
  const Vec3 p = u + r.number(a["distance"]) * (v - u).normalized();
  const bool plane = std::holds_alternative<Vec2>(from) && std::holds_alternative<Vec2>(toward);
  return vector_record("point", plane ? Value(in_plane(p)) : Value(p));
}

// Where two lines meet: how the ruler constructions of § 3.1 find a point
// (the product ab of Fig. 3.2(b), by similar triangles).
Definition intersection_object(const Reader& r, const YAML::Node& a) {
  if (!a.IsSequence() || a.size() != 2) r.fail(a, "intersection takes two lines, [{through, direction}, {through, direction}]");
  g::Line lines[2];
  bool plane = true;  // the lines of a plane meet in it
  for (size_t i = 0; i < 2; ++i) {
    const YAML::Node l = a[i];
    if (!l.IsMap()) r.fail(l, "a line is {through: point, direction: vector}");
    r.check_keys(l, {"through", "direction"}, "line");
    if (!l["through"] || !l["direction"]) r.fail(l, "a line needs a point it goes through and a direction");
    const Value through = r.plane_or_space_vector(l["through"]), direction = r.plane_or_space_vector(l["direction"]);
    plane = plane && std::holds_alternative<Vec2>(through) && std::holds_alternative<Vec2>(direction);
    lines[i] = g::Line{std::get<Vec3>(embedded(through)), std::get<Vec3>(embedded(direction))};
  }
  const auto m = g::intersect(lines[0], lines[1]);
  if (!m) r.fail(a, m.error().message);
  Record rec = vector_record("point", plane ? Value(in_plane(m->point)) : Value(m->point));
  rec.set("s", m->s);
  rec.set("t", m->t);
  return rec;
}

Definition solution_space_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"matrix", "rhs"}, "solution_space");
  const YAML::Node M = a["matrix"];
  if (!M || !M.IsSequence() || M.size() != 2) r.fail(a, "solution_space takes a 2x2 matrix and a right-hand side");
  g::MatX m(2, 2);
  for (int i = 0; i < 2; ++i) {
    if (!M[i].IsSequence() || M[i].size() != 2) r.fail(M[i], "a row of two numbers");
    for (int j = 0; j < 2; ++j) m(i, j) = r.number(M[i][j]);
  }
  const Vec3 b = r.vector(a["rhs"]);
  auto s = g::solve_linear_system(m, b.head(2));  // § 3.6
  if (!s) r.fail(a, s.error().message);
  Record rec;
  rec.kind = "solution space";
  rec.set("particular", in_dimension(s->particular, 2));  // the system is of the plane
  if (s->homogeneous.cols() > 0) rec.set("direction", in_dimension(s->homogeneous.col(0), 2));
  return rec;
}

}  // namespace

std::vector<ObjectKind> space_object_kinds() {
  return {
      {"number", number_object, {}},
      {"point", point_object, {}},
      {"vector", vector_object, {}},
      {"basis", basis_object, {}},
      {"dual_of", dual_of_object, {}},
      {"frame", frame_object, {}},
      {"coordinates", coordinates_object, {}},
      {"linear_function", linear_function_object, {}},
      {"change_of_frame", change_of_frame_object, {}},
      {"along", along_object, {}},
      {"intersection", intersection_object, {}},
      {"solution_space", solution_space_object, {}},
  };
}

}  // namespace geofig::scene
