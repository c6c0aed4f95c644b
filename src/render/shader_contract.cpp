#include "render/shader_contract.h"

#include "draw/whole_mark.h"

namespace geofig::render {

namespace {

struct Constant {
  const char* glsl_name;
  int value;
};

// One row per value of the enums (and flags) in shader_contract.h.
// Every style is below the behind-translucent flag that is added to it.
static_assert(int(draw::HiddenStyle::on_top) < kHiddenBehindTranslucent);

constexpr Constant kConstants[] = {
    {"KIND_STROKE", int(InkKind::stroke)},
    {"KIND_POINT", int(InkKind::point)},
    {"KIND_TRIANGLE", int(InkKind::triangle)},
    {"HIDDEN_HIDE", int(draw::HiddenStyle::hide)},
    {"HIDDEN_DASHED", int(draw::HiddenStyle::dashed)},
    {"HIDDEN_FADED", int(draw::HiddenStyle::faded)},
    {"HIDDEN_ON_TOP", int(draw::HiddenStyle::on_top)},
    {"HIDDEN_BEHIND_TRANSLUCENT", kHiddenBehindTranslucent},
    {"INK_PASS_HIDDEN", int(InkPass::hidden)},
    {"INK_PASS_BETWEEN_LAYERS", int(InkPass::between_layers)},
    {"INK_PASS_FRONT", int(InkPass::front)},
    {"SHADING_UNLIT", int(draw::Shading::unlit)},
    {"SHADING_FLAT", int(draw::Shading::flat)},
    {"SHADING_LIT", int(draw::Shading::lit)},
    {"MESH_PASS_OPAQUE", int(MeshPass::opaque)},
    {"MESH_PASS_PEEL", int(MeshPass::peel)},
    {"FACES_ALL", int(Faces::all)},
    {"FACES_AWAY", int(Faces::facing_away)},
    {"FACES_EYE", int(Faces::facing_eye)},
    {"ID_MODE_COLOR", int(IdMode::color)},
    {"ID_MODE_OBJECT_ID", int(IdMode::object_id)},
    {"WHOLE_MARK_SAMPLES", draw::kWholeMarkSamples},
    {"WHOLE_MARK_HIDDEN_FROM", draw::kWholeMarkHiddenFrom},
};

}  // namespace

const std::string& shader_contract_glsl() {
  static const std::string text = [] {
    std::string s = "// Generated from render/shader_contract.h.\n";
    for (const Constant& c : kConstants) s += "const int " + std::string(c.glsl_name) + " = " + std::to_string(c.value) + ";\n";
    return s;
  }();
  return text;
}

}  // namespace geofig::render
