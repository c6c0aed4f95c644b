// The affine space (P, L, φ): points, free vectors, affine coordinate systems
// and the affine space of solutions of a linear system (notes ch. 3).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// φ(x, y): the free vector of the pair of points (x, y), given by their
// coordinates in one affine coordinate system (§ 20, axiom A1; eq. 3.12).
VecX free_vector(const VecX& x, const VecX& y);

// a # v: the point x with φ(a, x) = v (§ 20).
VecX attach(const VecX& a, const VecX& v);

// An affine coordinate system (o, beta) (§ 3.5): an origin and a basis, both
// in the coordinates of a common reference system (the world).
struct AffineFrame {
  VecX origin;
  BasisMatrix basis;
};

// Checks that the frame's basis is a basis of the origin's space.
Result<AffineFrame> make_affine_frame(VecX origin, BasisMatrix basis);

// x_beta: the coordinates of the position vector φ(o, x) in beta (eq. 3.15).
VecX coordinates_in(const AffineFrame& frame, const VecX& x_in_world);

// The point o # (beta x_beta) with the given coordinates (eq. 3.15).
VecX point_from(const AffineFrame& frame, const VecX& x_in_frame);

// The change of affine coordinates x_beta = A x'_beta' + o'_beta (eq. 3.19)
// from (o', beta') to (o, beta): the columns of A are the coordinates of the
// vectors of beta' in beta, and o'_beta those of φ(o, o') (eq. 3.16-3.18).
struct AffineChange {
  MatX A;
  VecX o_prime_in_beta;
  VecX apply(const VecX& x_prime_in_beta_prime) const { return A * x_prime_in_beta_prime + o_prime_in_beta; }
};
AffineChange affine_change(const AffineFrame& from_primed, const AffineFrame& to_unprimed);

// The affine space of solutions of M x = b (§ 3.6): one particular solution
// and a basis of the solutions of the homogeneous system M v = 0 (eq. 3.21,
// 3.22). The particular solution is the one a hand computation by Gauss-Jordan
// elimination gives, with every free unknown set to zero (for eq. 3.20 it is
// [2, 0], as in the notes), and each homogeneous basis vector sets one free
// unknown to 1 ([-1, 1]). Fails when the system has no solution.
struct SolutionSpace {
  VecX particular;
  MatX homogeneous;  // columns; zero columns when the solution is unique
};
Result<SolutionSpace> solve_linear_system(const MatX& M, const VecX& b);

}  // namespace geofig::geometry
