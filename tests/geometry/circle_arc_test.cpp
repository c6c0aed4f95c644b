// The circular arc of eq. 7.12 against an independent computation: the start
// point turned by the rotation matrix of eq. 7.25 (built by Eigen's own
// AngleAxis here, not the core's), its tangent against a central difference.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/circle_arc.h"

namespace geofig::geometry {
namespace {

TEST(CircleArc, IsThePathOfAPointTurningAboutTheAxis) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 200; ++k) {
    const Vec3 x(u(rng), u(rng), u(rng)), through(u(rng), u(rng), u(rng)), axis(u(rng), u(rng), u(rng));
    const double angle = 2 * u(rng);
    const auto arc = arc_of_point(x, through, axis, angle);
    ASSERT_TRUE(arc.ok());
    EXPECT_NEAR((point_on(*arc, 0) - x).norm(), 0, 1e-12);
    for (double s : {0.25, 0.5, 1.0}) {
      const double t = s * angle;
      const Vec3 expected = through + Eigen::AngleAxisd(t, axis.normalized()).toRotationMatrix() * (x - through);
      EXPECT_NEAR((point_on(*arc, t) - expected).norm(), 0, 1e-12) << "case " << k << " t " << t;
      const double h = 1e-6;
      const Vec3 derivative = (point_on(*arc, t + h) - point_on(*arc, t - h)) / (2 * h);
      const Vec3 tangent = tangent_at(*arc, t);
      EXPECT_NEAR(tangent.norm(), 1, 1e-12);
      EXPECT_NEAR((tangent - (angle < 0 ? -1.0 : 1.0) * derivative.normalized()).norm(), 0, 1e-8);
    }
  }
}

TEST(CircleArc, DropsThePartOfFromAlongTheAxis) {
  const auto arc = circle_arc(Vec3(1, 2, 3), Vec3(0, 0, 2), Vec3(1, 0, 5), 0.5, std::numbers::pi / 2);
  ASSERT_TRUE(arc.ok());
  EXPECT_EQ(arc->axis, Vec3::UnitZ());
  EXPECT_EQ(arc->from, Vec3::UnitX());
  EXPECT_NEAR((point_on(*arc, arc->angle) - Vec3(1, 2.5, 3)).norm(), 0, 1e-15);
}

TEST(CircleArc, RefusesADegenerateArc) {
  EXPECT_FALSE(circle_arc(Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), 1, 1).ok());
  EXPECT_FALSE(circle_arc(Vec3::Zero(), Vec3::UnitZ(), Vec3(0, 0, 3), 1, 1).ok());
  EXPECT_FALSE(arc_of_point(Vec3(0, 0, 2), Vec3::Zero(), Vec3::UnitZ(), 1).ok()) << "a point on the axis";
}

}  // namespace
}  // namespace geofig::geometry
