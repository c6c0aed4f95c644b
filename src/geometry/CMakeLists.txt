# geofig::geometry — the mathematics of the notes. Eigen only, no I/O.
add_library(geofig_geometry STATIC
  independence.cpp
  change_of_basis.cpp
  vector_product.cpp
  dual_basis.cpp
  matrix_equations.cpp
  affine_space.cpp
  line_intersection.cpp
  motion.cpp
  motion_algebra.cpp
  rotation.cpp
  axis_of_motion.cpp
  angle_axis.cpp
  circle_arc.cpp
  euler_vector.cpp
  quaternion.cpp
  rotation_eigen.cpp
  euler_angles.cpp
  rotation_space.cpp
  twist.cpp
  twist_exponential.cpp
  dh_chain.cpp
  joint_chain.cpp
  product_of_exponentials.cpp
  pose_interpolation.cpp
  ellipsoid.cpp
)
add_library(geofig::geometry ALIAS geofig_geometry)
geofig_module_headers(geofig_geometry geometry)
target_link_libraries(geofig_geometry PUBLIC Eigen3::Eigen)
geofig_warnings(geofig_geometry)
