// The `let:` kinds of the motions: rotations in every representation
// (§ 7), rigid motions (eq. 4.4-4.7), their axes (§ 29-31), moved points,
// Euler angles, the Rodrigues construction (eq. 7.1-7.14) and robots.
#include <cmath>
#include <string>

#include "geometry/angle_axis.h"
#include "geometry/axis_of_motion.h"
#include "geometry/euler_angles.h"
#include "geometry/euler_vector.h"
#include "geometry/motion.h"
#include "geometry/quaternion.h"
#include "geometry/rotation.h"
#include "geometry/tolerance.h"
#include "scene/object_kind.h"
#include "scene/robot_object.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;

Record rotation_record(const Mat3& R) {
  Record rec;
  rec.kind = "rotation";
  rec.main = "matrix";
  rec.set("matrix", R);
  const auto pairs = g::angle_axis_from_rotation(R);  // eq. 7.37, 7.38
  rec.set("angle", pairs.identity ? 0.0 : pairs.pairs[0].angle);
  rec.set("axis", pairs.identity ? Vec3(Vec3::UnitZ()) : pairs.pairs[0].axis);
  rec.set("euler_vector", g::log_rotation(R));  // eq. 7.39
  const g::Quaternion q = g::quaternion_from_rotation(R);  // eq. 7.69
  rec.set("q_scalar", q(0));
  rec.set("q_vector", Vec3(q.tail<3>()));
  return rec;
}

// The axis sequence of Euler angles: `order: zyx` (the default), turning
// about the rotating axes unless `extrinsic: true` (the fixed ones).
g::EulerSequence euler_sequence(const Reader& r, const YAML::Node& n) {
  const bool extrinsic = n["extrinsic"] && r.boolean(n["extrinsic"]);
  const std::string order = n["order"] ? r.word(n["order"]) : "zyx";
  const auto s = g::parse_euler_sequence(order, !extrinsic);
  if (!s) {
    r.fail(n["order"], "an Euler order is three axes, no two neighbours equal: xyz yzx zxy xzy zyx yxz (Tait-Bryan) "
                       "or xyx xzx yxy yzy zxz zyz (proper Euler)");
  }
  return *s;
}

// How far a typed matrix may be from SO(3): up to 0.1, for numbers typed
// with two digits; beyond that even the zero matrix (||R^T R - I|| = 1.7,
// det R = 0) would pass, and it is no rotation at any tolerance.
double rotation_tolerance(const Reader& r, const YAML::Node& n) {
  constexpr double kLoosest = 0.1;
  const double tol = r.number(n);
  if (!(tol > 0 && tol <= kLoosest)) r.fail(n, "a rotation's tolerance is a number above 0 and at most 0.1");
  return tol;
}

Mat3 rotation_from_spec(const Reader& r, const YAML::Node& n) {
  if (n.IsScalar()) {  // a rotation's name, or an expression of rotations: 'R2 * R1', 'rotation(ez, 1)^3'
    const Value given = r.value(n);
    const Value v = embedded(given);  // a rotation object is one of space: rotation2d(t) turns about ez
    const Mat3* M = std::get_if<Mat3>(&v);
    if (!M) r.fail(n, std::string("a rotation's expression gives a matrix, this gives ") + type_name(given));
    if (auto ok = g::check_rotation(*M); !ok) r.fail(n, ok.error().message);
    return *M;
  }
  r.check_keys(n, {"matrix", "axis", "angle", "euler_vector", "quaternion", "tolerance", "euler", "order", "extrinsic"},
               "rotation");
  const double tol = n["tolerance"] ? rotation_tolerance(r, n["tolerance"]) : g::kRotationTolerance;
  if (n["euler"]) {  // Euler angles [a, b, c] about the axes of `order`
    const YAML::Node e = n["euler"];
    if (!e.IsSequence() || e.size() != 3) r.fail(e, "euler is three angles, [a, b, c], about the axes of order");
    return g::rotation_from_euler(euler_sequence(r, n), {r.number(e[0]), r.number(e[1]), r.number(e[2])});
  }
  if (n["matrix"]) {
    const Mat3 R = r.matrix(n["matrix"]);
    if (auto ok = g::check_rotation(R, tol); !ok) r.fail(n["matrix"], ok.error().message);  // eq. 4.24-4.26
    return R;
  }
  if (n["axis"]) {
    if (!n["angle"]) r.fail(n, "a rotation by axis needs its angle");
    auto axis = g::unit_axis(r.vector(n["axis"]));
    if (!axis) r.fail(n["axis"], axis.error().message);
    return g::rotation_from_angle_axis({r.number(n["angle"]), *axis});  // eq. 7.17
  }
  if (n["euler_vector"]) return g::exp_euler_vector(r.vector(n["euler_vector"]));  // eq. 7.51
  if (n["quaternion"]) {
    const YAML::Node q = n["quaternion"];
    if (!q.IsSequence() || q.size() != 4) r.fail(q, "a quaternion is [q1, q2, q3, q4], q1 the scalar part");
    const g::Quaternion v(r.number(q[0]), r.number(q[1]), r.number(q[2]), r.number(q[3]));
    auto unit = g::unit_quaternion(v);
    if (!unit) r.fail(q, unit.error().message);
    if (std::abs(v.norm() - 1.0) > tol) {
      r.fail(q, "the quaternion has norm " + std::to_string(v.norm()) + ", not 1: it is not a rotation (eq. 7.53)");
    }
    return g::rotation_from_quaternion(*unit);  // eq. 7.62
  }
  r.fail(n, "a rotation needs a matrix, an axis and angle, an euler_vector, a quaternion or euler angles");
}

// A motion object as a motion of space (a plane one in z = 0, as it is drawn).
g::Motion motion_named(const Reader& r, const YAML::Node& n) {
  const Record& mr = object_of(r, n, "motion");
  return {std::get<Mat3>(embedded(*mr.field("R"))), vector_field(mr, "o_prime")};
}

// The record of a motion: R, o' and the moved basis vectors b_i' (the
// columns of R, eq. 4.3), of the plane or of space as the motion is.
template <class Rotation, class Vector>
Record motion_record(const Rotation& R, const Vector& o) {
  Record rec;
  rec.kind = "motion";
  rec.set("R", R);
  rec.set("o_prime", o);  // the moved origin O' in (O, beta), eq. 4.4
  for (Eigen::Index i = 0; i < R.cols(); ++i) rec.set("b" + std::to_string(i + 1) + "_prime", Vector(R.col(i)));
  return rec;
}

Definition rotation_object(const Reader& r, const YAML::Node& a) { return rotation_record(rotation_from_spec(r, a)); }

// {rotation, translation}, or an expression of motions: 'n * m', 'm^3', 'motion(R, o)'
Definition motion_object(const Reader& r, const YAML::Node& a) {
  Mat3 R;
  Vec3 o;
  if (a.IsScalar()) {
    const Value v = r.value(a);
    // A plane motion (of plane values: motion(rotation2d(t), [1, 2])) stays one (eq. 4.7, 4.10).
    if (const PlaneMotion* pm = std::get_if<PlaneMotion>(&v)) return motion_record(pm->R, pm->o_prime);
    const Motion* mv = std::get_if<Motion>(&v);
    if (!mv) r.fail(a, std::string("a motion's expression gives a motion, this gives ") + type_name(v));
    R = mv->R;
    o = mv->o_prime;
  } else {
    r.check_keys(a, {"rotation", "translation"}, "motion");
    if (!a["rotation"]) r.fail(a, "a motion needs its rotation (and a translation o')");
    R = rotation_from_spec(r, a["rotation"]);
    o = a["translation"] ? r.vector(a["translation"]) : Vec3(Vec3::Zero());
  }
  auto m = g::make_motion(R, o);
  if (!m) r.fail(a, m.error().message);
  return motion_record(R, o);
}

Definition axis_of_motion_object(const Reader& r, const YAML::Node& a) {
  const g::Motion m = motion_named(r, a);
  const g::AxisOfMotion ax = g::axis_of_motion(m);  // § 29-31
  Record rec;
  rec.kind = "axis of motion";
  rec.set("case", std::string(g::to_string(ax.kind)));
  rec.set("direction", ax.direction);
  rec.set("P", ax.point);
  rec.set("P_rotated", ax.P_rotated);
  rec.set("P_moved", ax.P_moved);
  rec.set("o_prime", m.o_prime);
  rec.set("o_prime_r", ax.o_prime_r);
  rec.set("o_prime_sigma", ax.o_prime_sigma);
  rec.set("angle", ax.angle);
  rec.set("translation", ax.translation);
  return rec;
}

Definition moved_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"point", "by", "as"}, "moved");
  if (!a["point"] || !a["by"]) r.fail(a, "moved needs a point and the motion it is moved by");
  const g::Motion m = motion_named(r, a["by"]);
  const std::string how = a["as"] ? r.word(a["as"]) : "alibi";
  const Value given = r.plane_or_space_vector(a["point"]);
  const Vec3 x = std::get<Vec3>(embedded(given));
  Vec3 y;
  if (how == "alibi") y = g::alibi(m, x);                // eq. 4.7
  else if (how == "alias") y = g::alias_to_beta(m, x);   // eq. 4.4
  else r.fail(a["as"], "as must be alibi or alias");
  // A point of the plane moved by a motion of the plane stays in it.
  const bool plane = std::holds_alternative<Vec2>(given) && std::holds_alternative<Mat2>(*object_of(r, a["by"], "motion").field("R"));
  Record rec;
  rec.kind = "point";
  rec.main = "value";
  rec.set("value", plane ? Value(in_plane(y)) : Value(y));
  return rec;
}

// The Euler angles of a rotation in a sequence: a, b, c and whether it is at gimbal lock.
Definition euler_angles_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"of", "order", "extrinsic"}, "euler_angles");
  if (!a["of"]) r.fail(a, "euler_angles needs the rotation it describes, of: R");
  const g::EulerSequence seq = euler_sequence(r, a);
  const g::EulerAngles e = g::euler_from_rotation(seq, rotation_from_spec(r, a["of"]));
  Record rec;
  rec.kind = "euler angles";
  rec.set("a", e.angles[0]);
  rec.set("b", e.angles[1]);
  rec.set("c", e.angles[2]);
  rec.set("gimbal_lock", e.gimbal_lock ? 1.0 : 0.0);
  return rec;
}

Definition rodrigues_object(const Reader& r, const YAML::Node& a) {
  r.check_keys(a, {"axis", "angle", "vector"}, "rodrigues");
  if (!a["axis"] || !a["angle"] || !a["vector"]) r.fail(a, "rodrigues needs an axis, an angle and a vector");
  auto axis = g::unit_axis(r.vector(a["axis"]));
  if (!axis) r.fail(a["axis"], axis.error().message);
  const g::AngleAxis aa{r.number(a["angle"]), *axis};
  const Vec3 x = r.vector(a["vector"]);
  const auto c = g::rodrigues_construction(aa, x);  // eq. 7.1-7.14
  Record rec;
  rec.kind = "rodrigues construction";
  rec.set("x", x);
  rec.set("y", c.y);
  rec.set("v", *axis);
  rec.set("angle", aa.angle);
  rec.set("x_parallel", c.x_parallel);
  rec.set("x_perp", c.x_perp);
  rec.set("x_cross", c.x_cross);
  return rec;
}

Definition robot_chain_object(const Reader& r, const YAML::Node& a) { return robot_record(r, a); }  // robot_object.h

}  // namespace

std::vector<ObjectKind> motion_object_kinds() {
  // The ways of writing a rotation are not objects of their own: the
  // rotation's entry says how they are written.
  constexpr const char* kAxisAngle = "an axis and angle are a way to write a rotation: {rotation: {axis: ez, angle: 30 deg}}";
  return {
      {"rotation",
       rotation_object,
       {{"quaternion", "a quaternion is a way to write a rotation: {rotation: {quaternion: [q1, q2, q3, q4]}}"},
        {"euler", "Euler angles are a way to write a rotation: {rotation: {euler: [a, b, c], order: zyx}}"},
        {"euler_vector", "an Euler vector is a way to write a rotation: {rotation: {euler_vector: [x, y, z]}}"},
        {"axis", kAxisAngle},
        {"angle_axis", kAxisAngle},
        {"matrix", "a matrix is an expression, M: '[[1, 0, 0], [0, 1, 0], [0, 0, 1]]', or a rotation's: "
                   "{rotation: {matrix: [[...], [...], [...]]}}"}}},
      {"motion", motion_object, {{"translation", "a translation is a motion: {motion: 'translation([1, 0, 0])'}"}}},
      {"axis_of_motion", axis_of_motion_object, {}},
      {"moved", moved_object, {}},
      {"euler_angles", euler_angles_object, {}},
      {"rodrigues", rodrigues_object, {}},
      {"robot", robot_chain_object, {}},
  };
}

}  // namespace geofig::scene
