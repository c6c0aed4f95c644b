// Chapter 3 and 4.1: the affine space, affine frames, alias and alibi.
#include "geometry/affine_space.h"
#include "geometry/angle_axis.h"
#include "geometry/motion.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

TEST(AffineSpace, AxiomsA1AndA2) {
  test::Random r;
  for (int i = 0; i < 50; ++i) {
    const VecX x = r.vector(), y = r.vector(), z = r.vector();
    // A1: φ(x, z) = φ(x, y) ⊞ φ(y, z) (and the triangle of Fig. 3.9, eq. 3.12)
    EXPECT_TRUE(near(free_vector(x, z), VecX(free_vector(x, y) + free_vector(y, z)), 1e-12));
    // A2 and #: o # φ(o, x) = x
    EXPECT_TRUE(near(attach(x, free_vector(x, y)), y, 1e-12));
  }
}

TEST(AffineSpace, ChangeOfAffineCoordinatesEq319) {
  test::Random r(4);
  for (int i = 0; i < 50; ++i) {
    auto f = make_affine_frame(r.vector(), r.matrix());
    auto f_prime = make_affine_frame(r.vector(), r.matrix());
    ASSERT_TRUE(f.ok() && f_prime.ok());
    const VecX x_world = r.vector();
    const VecX x_beta = coordinates_in(*f, x_world);
    const VecX x_prime_beta_prime = coordinates_in(*f_prime, x_world);
    const AffineChange c = affine_change(*f_prime, *f);
    EXPECT_TRUE(near(c.apply(x_prime_beta_prime), x_beta, 1e-8));  // eq. 3.19
    EXPECT_TRUE(near(point_from(*f, x_beta), x_world, 1e-9));          // eq. 3.15
    // The columns of A are the coordinates of beta' in beta.
    EXPECT_TRUE(near(MatX(f->basis * c.A), f_prime->basis, 1e-9));
  }
}

TEST(AffineSpace, InconsistentSystemHasNoSolution) {
  MatX M(2, 2);
  M << 1, 1,
       -1, -1;
  auto s = solve_linear_system(M, Vec2(2, 2));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::inconsistent_system);
}

TEST(AffineSpace, UniqueSolutionHasNoHomogeneousPart) {
  MatX M(2, 2);
  M << 2, 1,
       1, 3;
  auto s = solve_linear_system(M, Vec2(3, 5));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->homogeneous.cols(), 0);
  EXPECT_TRUE(near(VecX(M * s->particular), Vec2(3, 5), 1e-12));
}

TEST(Motion, AliasAndAlibiAgree) {
  test::Random r(6);
  for (int i = 0; i < 100; ++i) {
    auto m = make_motion(rotation_from_angle_axis({r.uniform(-3, 3), r.unit_vector()}), r.vector());
    ASSERT_TRUE(m.ok());
    const Vec3 x = r.vector();
    // Alias: the same point in (O, beta) and (O', beta'), there and back (eq. 4.4, 4.5).
    EXPECT_TRUE(near(alias_to_beta(*m, alias_to_beta_prime(*m, x)), x, 1e-12));
    // Alibi: Y has in (O', beta') the coordinates X had in (O, beta) (§ 22),
    // so y_beta = alias(x_beta) = R x_beta + o' (eq. 4.7).
    const Vec3 y = alibi(*m, x);
    EXPECT_TRUE(near(alias_to_beta_prime(*m, y), x, 1e-12));
    EXPECT_TRUE(near(y, alias_to_beta(*m, x), 1e-12));
    // Motion keeps distances.
    const Vec3 x2 = r.vector();
    EXPECT_NEAR((alibi(*m, x) - alibi(*m, x2)).norm(), (x - x2).norm(), 1e-12);
    // The moved frame: origin o', basis the columns of R (eq. 4.3).
    EXPECT_TRUE(near(moved_frame(*m).basis, m->R));
  }
}

}  // namespace
}  // namespace geofig::geometry
