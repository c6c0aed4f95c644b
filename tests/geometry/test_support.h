// Shared fixtures of the geometry tests: seeded random samples and the hard
// cases every representation is fed (DESIGN.md, after Sophus / manif).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/angle_axis.h"
#include "geometry/types.h"

namespace geofig::geometry::test {

inline constexpr double kPi = std::numbers::pi;

// Matrices and vectors equal within tol (max-abs), with a readable failure.
template <class A, class B>
::testing::AssertionResult near(const A& a, const B& b, double tol = 1e-12) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << "shapes differ";
  const double d = (a - b).cwiseAbs().maxCoeff();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max difference " << d << " > " << tol << "\n" << a << "\nvs\n" << b;
}

class Random {
 public:
  explicit Random(unsigned seed = 20240601) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  Vec3 unit_vector() {
    std::normal_distribution<double> n;
    Vec3 v(n(gen_), n(gen_), n(gen_));
    return v.normalized();
  }
  Mat3 matrix() {
    Mat3 m;
    for (int i = 0; i < 9; ++i) m(i) = uniform(-2, 2);
    return m;
  }
  Vec3 vector() { return Vec3(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3)); }

 private:
  std::mt19937 gen_;
};

// The hard angles: 0, tiny, near pi, pi and -pi, plus ordinary ones.
inline std::vector<double> hard_angles() {
  return {0.0, 1e-8, -1e-8, 1e-4, 0.3, -1.2, kPi / 2, 2.5, kPi - 1e-9, -(kPi - 1e-9), kPi, -kPi};
}

// Axes along the coordinate axes (and their negatives) and generic ones.
inline std::vector<Vec3> hard_axes() {
  return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitX(), -Vec3::UnitZ(),
          Vec3(1, 1, 1).normalized(), Vec3(0.3, -0.8, 0.52).normalized(), Vec3(1, -2, 0).normalized()};
}

// Every hard angle with every hard axis, plus seeded random samples.
inline std::vector<AngleAxis> battery(int random_samples = 200) {
  std::vector<AngleAxis> out;
  for (double t : hard_angles())
    for (const Vec3& v : hard_axes()) out.push_back({t, v});
  Random r(7);
  for (int i = 0; i < random_samples; ++i) out.push_back({r.uniform(-kPi, kPi), r.unit_vector()});
  return out;
}

}  // namespace geofig::geometry::test
