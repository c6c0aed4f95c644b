// The three benchmark workloads of ../shared/WORKLOADS.md as DrawLists built
// directly in C++ (the scene-language versions come with the scene language).
#pragma once

#include <string>

#include "draw/draw_list.h"

namespace geofig::bench {

// WORKLOADS.md's camera: target T, elevation e, azimuth a (degrees), distance d, vertical fov f.
draw::Camera workload_camera(const draw::Vec3& target, double elevation_deg, double azimuth_deg, double distance,
                             double fov_deg);

draw::DrawList w1_dual_basis();
// Frame k of 120.
draw::DrawList w2_rotation_frame(int k);
// Reads bench-data's w3_points.csv (2000 rows).
draw::DrawList w3_quaternion_sphere(const std::string& csv_path);

}  // namespace geofig::bench
