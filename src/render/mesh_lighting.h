// How a lit surface is shaded, on the CPU: the two soft lights near the camera
// that the mesh shader lights with, and the shader's lit colour, term for term
// (shaders/mesh.frag), so a vector page can paint a lit surface with the
// colours the PNG gives it.
#pragma once

#include "draw/camera.h"
#include "draw/primitives.h"

namespace geofig::render {

struct MeshLights {
  draw::Vec3 key, fill;  // towards the key and the fill light, world, unit
};

// The lights of a panel seen by `camera`: above-left and below-right of the eye.
MeshLights mesh_lights(const draw::Camera& camera);

// mesh.frag's lit colour of `color` (sRGB as the style gives it) where the
// surface's unit normal is `normal` and `to_eye` the unit direction from it
// to the eye; two-sided, as the shader is. Alpha as given.
draw::Rgba lit_color(const draw::Rgba& color, draw::Vec3 normal, const draw::Vec3& to_eye, const MeshLights& lights);

}  // namespace geofig::render
