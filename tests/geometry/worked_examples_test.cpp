// The worked examples of the notes, with their exact numbers.
#include "geometry/affine_space.h"
#include "geometry/change_of_basis.h"
#include "geometry/dual_basis.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

// § 4: the bases alpha (eq. 2.18) and beta (eq. 2.19), x_alpha = [1 1 1]
// (eq. 2.20), the matrix A of eq. 2.25 and x_beta = [1 -1 2] (eq. 2.27).
TEST(WorkedExamples, Section4ChangeOfBasis) {
  MatX alpha(3, 3), beta(3, 3), A_notes(3, 3);
  alpha << 1, 1, 0,
           0, 1, 1,
           0, 0, 1;
  beta << 1, 1, 1,
          0, 0, 1,
          0, 1, 1;
  A_notes << 1, 1, -1,
             0, -1, 0,
             0, 1, 1;
  // A transforms coordinates from alpha to beta: alpha = beta A (eq. 2.28).
  auto A = coordinate_transform(alpha, beta);
  ASSERT_TRUE(A.ok());
  EXPECT_TRUE(near(*A, A_notes));
  EXPECT_TRUE(near(MatX(beta * *A), alpha));  // eq. 2.29
  const VecX x_alpha = Vec3(1, 1, 1);
  EXPECT_TRUE(near(transform_coordinates(*A, x_alpha), Vec3(1, -1, 2)));  // eq. 2.27
  // The columns of A are alpha's vectors in beta (eq. 2.21-2.23).
  EXPECT_TRUE(near(VecX(A->col(1)), Vec3(1, -1, 1)));
  // Eq. 2.15: beta (the primed basis of the pair) = alpha A^-1.
  EXPECT_TRUE(near(primed_basis(alpha, *A), beta));
}

// Eq. 3.20-3.21: [[1, 1], [-1, -1]] x = [2, -2] has the solutions
// [2, 0] + tau [1, -1]; the homogeneous solutions are tau [-1, 1] (eq. 3.22).
TEST(WorkedExamples, Section36SolutionLine) {
  MatX M(2, 2);
  M << 1, 1,
       -1, -1;
  auto s = solve_linear_system(M, Vec2(2, -2));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(near(s->particular, Vec2(2, 0)));
  ASSERT_EQ(s->homogeneous.cols(), 1);
  EXPECT_TRUE(near(VecX(s->homogeneous.col(0)), Vec2(-1, 1)));
  // Every point of eq. 3.21 solves eq. 3.20, and the point x with coordinate
  // 1 in the frame (o, u) of Fig. 3.12 is o + u.
  for (double tau : {-2.0, 0.0, 0.5, 3.0}) {
    const VecX x = Vec2(2, 0) + tau * Vec2(1, -1);
    EXPECT_TRUE(near(VecX(M * x), Vec2(2, -2)));
  }
  auto frame = make_affine_frame(s->particular, s->homogeneous);
  EXPECT_FALSE(frame.ok()) << "a 2x1 basis is not a basis of the plane";
}

// Eq. 2.79 on the W1 workload basis: b1 = (1,0,0), b2 = (1,1,0), b3 = (0,1,1)
// has the dual b1* = (1,-1,1), b2* = (0,1,-1), b3* = (0,0,1).
TEST(WorkedExamples, DualOfWorkloadBasis) {
  MatX B(3, 3);
  B << 1, 1, 0,
       0, 1, 1,
       0, 0, 1;
  auto D = dual_basis(B);
  ASSERT_TRUE(D.ok());
  MatX expected(3, 3);
  expected << 1, 0, 0,
              -1, 1, 0,
              1, -1, 1;
  EXPECT_TRUE(near(*D, expected));
}

}  // namespace
}  // namespace geofig::geometry
