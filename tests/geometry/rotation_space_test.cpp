// § 7.4: the rotation-space diagrams of Fig. 7.2 and their identified points.
#include "geometry/rotation_space.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::kPi;
using test::near;

Vec3 in_plane(double phi) { return Vec3(std::cos(phi), std::sin(phi), 0.0); }

TEST(RotationSpace, CylinderPointsEndOnTheUnitCylinder) {
  for (double phi : {0.0, 1.0, 2.5}) {
    for (double t : {-3.0, 0.0, 1.0, kPi}) {
      const Vec3 p = diagram_point(RotationDiagram::cylinder, {t, in_plane(phi)});
      EXPECT_NEAR(p.head<2>().norm(), 1.0, 1e-15);
      EXPECT_NEAR(p.z(), t, 1e-15);
    }
  }
}

TEST(RotationSpace, CylinderIdentifications) {
  const auto C = RotationDiagram::cylinder;
  // The middle circle theta = 0 is the identity, every point of it.
  EXPECT_TRUE(same_rotation(C, diagram_point(C, {0.0, in_plane(0.1)}), diagram_point(C, {0.0, in_plane(2.0)})));
  // Opposite points of the top rim are one rotation.
  EXPECT_TRUE(same_rotation(C, diagram_point(C, {kPi, in_plane(0.4)}), diagram_point(C, {kPi, in_plane(0.4 + kPi)})));
  // The top rim is glued to the (open) bottom rim: [pi, v] = [-pi, v].
  EXPECT_TRUE(same_rotation(C, diagram_point(C, {kPi, in_plane(0.4)}), diagram_point(C, {-kPi, in_plane(0.4)})));
  // [theta, v] and [-theta, -v] are the same; [theta, v] and [theta, -v] are not.
  EXPECT_TRUE(same_rotation(C, diagram_point(C, {1.0, in_plane(0.4)}), diagram_point(C, {-1.0, -in_plane(0.4)})));
  EXPECT_FALSE(same_rotation(C, diagram_point(C, {1.0, in_plane(0.4)}), diagram_point(C, {1.0, -in_plane(0.4)})));
  EXPECT_FALSE(same_rotation(C, diagram_point(C, {1.0, in_plane(0.4)}), diagram_point(C, {1.1, in_plane(0.4)})));
}

TEST(RotationSpace, ConeAndDisc) {
  const auto K = RotationDiagram::cone, D = RotationDiagram::disc;
  // Only the apex is the identity now.
  EXPECT_TRUE(near(diagram_point(K, {0.0, in_plane(1.0)}), Vec3::Zero()));
  // The cone over theta v projects onto the disc of Euler vectors, radius pi.
  for (double t : {-kPi + 0.01, -1.0, 0.5, kPi}) {
    const Vec3 k = diagram_point(K, {t, in_plane(0.7)});
    const Vec3 d = diagram_point(D, {t, in_plane(0.7)});
    EXPECT_TRUE(near(Vec3(k.x(), k.y(), 0.0), d));
    EXPECT_LE(d.norm(), kPi + 1e-15);
  }
  // Both halves of the cone meet on the disc: [t, v] and [-t, -v] share a point.
  EXPECT_TRUE(near(diagram_point(D, {1.0, in_plane(0.7)}), diagram_point(D, {-1.0, -in_plane(0.7)}), 1e-15));
  // Opposite points of the disc's boundary are the same rotation by pi...
  EXPECT_TRUE(same_rotation(D, kPi * in_plane(0.7), -kPi * in_plane(0.7)));
  // ...but opposite points inside it are not.
  EXPECT_FALSE(same_rotation(D, 3.0 * in_plane(0.7), -3.0 * in_plane(0.7)));
}

TEST(RotationSpace, SphereHemispheresAndAntipodes) {
  const auto S = RotationDiagram::sphere;
  for (double t : {-kPi + 1e-9, -2.0, 0.0, 1.0, kPi}) {
    const Vec3 p = diagram_point(S, {t, in_plane(0.3)});
    EXPECT_NEAR(p.norm(), 1.0, 1e-15);     // on the unit sphere
    EXPECT_GE(p.z(), -1e-15);              // theta in (-pi, pi]: the upper hemisphere
    EXPECT_TRUE(same_rotation(S, p, antipode(p)));  // the lower hemisphere completes it
  }
  // The identity is the north pole; a rotation by pi lies on the equator.
  EXPECT_TRUE(near(diagram_point(S, {0.0, in_plane(0.3)}), Vec3::UnitZ(), 1e-15));
  EXPECT_NEAR(diagram_point(S, {kPi, in_plane(0.3)}).z(), 0.0, 1e-15);
  EXPECT_FALSE(same_rotation(S, diagram_point(S, {1.0, in_plane(0.3)}), diagram_point(S, {1.0, in_plane(1.3)})));
}

TEST(RotationSpace, CanonicalKeyIsSharedByEqualRotations) {
  const Quaternion q(0.0, 0.6, -0.8, 0.0);  // a rotation by pi
  EXPECT_TRUE(near(canonical_quaternion(q), canonical_quaternion(-q)));
  const Quaternion p(0.5, 0.5, 0.5, 0.5);
  EXPECT_TRUE(near(canonical_quaternion(-p), p));
}

}  // namespace
}  // namespace geofig::geometry
