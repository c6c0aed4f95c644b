// The interface between the C++ renderer and its shaders, typed: the codes
// the shaders switch on are these enums, and the GLSL constants the shaders
// compare with (KIND_STROKE, HIDDEN_DASHED, INK_PASS_FRONT, …) are generated
// from the same table and prepended to every stage (Program), so the two sides
// cannot drift apart. The vertex layouts the shaders read are checked against
// their attribute offsets at compile time (gpu_resources.cpp).
#pragma once

#include <string>

#include "draw/primitives.h"

namespace geofig::render {

// ink.frag: what a primitive is (InkVertex::style[0]).
enum class InkKind : int { stroke = 0, point = 1, triangle = 2 };
// ink.frag: how its parts hidden behind an opaque surface are drawn (style[2])
// is draw::HiddenStyle's value, and mesh.frag's u_shading draw::Shading's:
// the shaders compare with the constants made from those enums (HIDDEN_*,
// SHADING_*), so there is one vocabulary from the DrawList to the GPU.
// Added to a HiddenStyle: the parts behind translucent surfaces are drawn in
// the hidden style too (draw::StrokeStyle::hidden_behind_translucent).
inline constexpr int kHiddenBehindTranslucent = 4;
// ink.frag u_pass: which ink pass draws.
enum class InkPass : int { hidden = 0, between_layers = 1, front = 2 };
// mesh.frag u_peel: the opaque pass, or a pass of depth peeling.
enum class MeshPass : int { opaque = 0, peel = 1 };
// mesh.frag u_face: which fragments a pass keeps.
enum class Faces : int { all = 0, facing_away = 1, facing_eye = 2 };
// ink.frag and mesh.frag u_id_mode: colour, or the object id of each pixel.
enum class IdMode : int { color = 0, object_id = 1 };

// "const int KIND_STROKE = 0;\n…" for every value above.
const std::string& shader_contract_glsl();

}  // namespace geofig::render
