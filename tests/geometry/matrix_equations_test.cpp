// § 15-17: Kronecker product, vec, T(m×n), A X B = C and its two variants.
#include "geometry/matrix_equations.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

MatX random_matrix(test::Random& r, Eigen::Index m, Eigen::Index n) {
  MatX A(m, n);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = r.uniform(-2, 2);
  return A;
}

TEST(Kronecker, BlockStructureAndTranspose) {
  MatX A(2, 2), B(1, 2);
  A << 1, 2,
       3, 4;
  B << 5, 6;
  MatX expected(2, 4);
  expected << 5, 6, 10, 12,
              15, 18, 20, 24;  // eq. 2.81
  EXPECT_TRUE(near(kronecker(A, B), expected));
  test::Random r;
  const MatX C = random_matrix(r, 2, 3), D = random_matrix(r, 3, 2), E = random_matrix(r, 2, 2);
  EXPECT_TRUE(near(MatX(kronecker(C, D).transpose()), kronecker(C.transpose(), D.transpose())));
  EXPECT_TRUE(near(kronecker(kronecker(C, D), E), kronecker(C, kronecker(D, E)), 1e-12));  // associative
}

TEST(Vectorize, StacksColumns) {
  MatX A(2, 3);
  A << 1, 3, 5,
       2, 4, 6;
  VecX expected(6);
  expected << 1, 2, 3, 4, 5, 6;  // eq. 2.83
  EXPECT_TRUE(near(vectorize(A), expected));
  EXPECT_TRUE(near(unvectorize(expected, 2, 3), A));
}

TEST(TranspositionPermutation, TransposesAndIsOrthogonal) {
  test::Random r;
  for (auto [m, n] : {std::pair{2, 3}, std::pair{3, 3}, std::pair{4, 1}}) {
    const MatX A = random_matrix(r, m, n);
    const MatX T = transposition_permutation(m, n);
    EXPECT_TRUE(near(VecX(T * vectorize(A)), vectorize(A.transpose())));              // § 16
    EXPECT_TRUE(near(transposition_permutation(n, m), MatX(T.transpose())));           // eq. 2.87
    EXPECT_TRUE(near(MatX(transposition_permutation(n, m) * T), MatX(MatX::Identity(m * n, m * n))));  // eq. 2.85
  }
}

TEST(MatrixEquations, VecOfProductIsKroneckerTimesVec) {
  test::Random r(2);
  const MatX A = random_matrix(r, 2, 3), X = random_matrix(r, 3, 4), B = random_matrix(r, 4, 2);
  EXPECT_TRUE(near(vectorize(A * X * B), VecX(kronecker(B.transpose(), A) * vectorize(X)), 1e-12));  // eq. 2.89
}

TEST(MatrixEquations, SolvesAXBEqualsC) {
  test::Random r(3);
  const MatX A = random_matrix(r, 3, 3), X = random_matrix(r, 3, 2), B = random_matrix(r, 2, 2);
  auto solved = solve_axb_equals_c(A, B, A * X * B);  // eq. 2.92
  ASSERT_TRUE(solved.ok());
  EXPECT_TRUE(near(*solved, X, 1e-9));
}

TEST(MatrixEquations, RefusesANonUniqueSystem) {
  MatX A = MatX::Zero(2, 2);
  A(0, 0) = 1;
  auto solved = solve_axb_equals_c(A, MatX::Identity(2, 2), MatX::Identity(2, 2));
  ASSERT_FALSE(solved.ok());
  EXPECT_EQ(solved.error().kind, ErrorKind::not_unique);
}

TEST(MatrixEquations, SolutionsOfAXBEqualsX) {
  // A = R (a rotation about z), B = R^T: X commutes with R. The solutions of
  // R X R^T = X are spanned by I, [e_z]_× and e_z e_z^T — dimension 3 — and
  // with X^T = X only the symmetric ones, I and e_z e_z^T (eq. 2.97).
  Mat3 R;
  const double c = std::cos(0.7), s = std::sin(0.7);
  R << c, -s, 0,
       s, c, 0,
       0, 0, 1;
  const auto all = solve_axb_equals_x(R, R.transpose());  // eq. 2.94
  EXPECT_EQ(all.size(), 3u);
  for (const MatX& X : all) EXPECT_TRUE(near(MatX(R * X * R.transpose()), X, 1e-12));
  const auto sym = solve_axb_equals_x_symmetric(R, R.transpose());
  EXPECT_EQ(sym.size(), 2u);
  for (const MatX& X : sym) {
    EXPECT_TRUE(near(MatX(R * X * R.transpose()), X, 1e-12));
    EXPECT_TRUE(near(MatX(X.transpose()), X, 1e-12));
  }
}

}  // namespace
}  // namespace geofig::geometry
