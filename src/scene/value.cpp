#include "scene/value.h"

namespace geofig::scene {

const char* type_name(const Value& v) {
  switch (v.index()) {
    case 0: return "a number";
    case 1: return "a vector";
    case 2: return "a matrix";
    case 4: return "a motion";
    case 5: return "a quaternion";
    case 6: return "a 2D vector";
    case 7: return "a 2x2 matrix";
    case 8: return "a 2D motion";
    default: return "a word";
  }
}

int dimension_of_value(const Value& v) {
  if (std::holds_alternative<Vec3>(v) || std::holds_alternative<Mat3>(v) || std::holds_alternative<Motion>(v)) return 3;
  if (std::holds_alternative<Vec2>(v) || std::holds_alternative<Mat2>(v) || std::holds_alternative<PlaneMotion>(v)) return 2;
  return 0;
}

Vec3 embedded(const Vec2& v) { return Vec3(v.x(), v.y(), 0.0); }

Mat3 embedded(const Mat2& A) {
  Mat3 M = Mat3::Identity();
  M.topLeftCorner<2, 2>() = A;
  return M;
}

Motion embedded(const PlaneMotion& m) { return Motion{embedded(m.R), embedded(m.o_prime)}; }

Value embedded(const Value& v) {
  if (auto* x = std::get_if<Vec2>(&v)) return embedded(*x);
  if (auto* A = std::get_if<Mat2>(&v)) return embedded(*A);
  if (auto* m = std::get_if<PlaneMotion>(&v)) return embedded(*m);
  return v;
}

Vec2 in_plane(const Vec3& v) { return v.head<2>(); }

Mat2 in_plane(const Mat3& A) { return A.topLeftCorner<2, 2>(); }

PlaneMotion in_plane(const Motion& m) { return PlaneMotion{in_plane(m.R), in_plane(m.o_prime)}; }

Value in_plane(const Value& v) {
  if (auto* x = std::get_if<Vec3>(&v)) return in_plane(*x);
  if (auto* A = std::get_if<Mat3>(&v)) return in_plane(*A);
  if (auto* m = std::get_if<Motion>(&v)) return in_plane(*m);
  return v;
}

const Value* Record::field(const std::string& name) const {
  for (const auto& [k, v] : fields) {
    if (k == name) return &v;
  }
  return nullptr;
}

void Record::set(const std::string& name, Value v) {
  for (auto& [k, old] : fields) {
    if (k == name) {
      old = std::move(v);
      return;
    }
  }
  fields.emplace_back(name, std::move(v));
}

Vec3 vector_field(const Record& r, const std::string& name) { return std::get<Vec3>(embedded(*r.field(name))); }

}  // namespace geofig::scene
