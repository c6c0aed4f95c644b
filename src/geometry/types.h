// Coordinate types of the geometry core. Coordinates are always *of* something
// *in* a basis (frames in names where they matter, e.g. x_in_beta).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace geofig::geometry {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

// A basis as a matrix whose columns are the coordinates of its vectors in the
// standard basis sigma, as the notes write beta = [b1 b2 b3] (eq. 2.18, 2.19).
using BasisMatrix = MatX;

}  // namespace geofig::geometry
