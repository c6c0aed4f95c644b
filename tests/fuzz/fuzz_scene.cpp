// Fuzz target: the scene loader, whole — YAML, objects, items, expressions,
// labels, the DrawList. Any input must end in a scene or a SceneError; any
// other exception, crash, sanitizer report, hang or blow-up is a finding.
// What it runs is what every back end runs before it draws: the scene read,
// evaluated (an animation at its middle frame), its labels typeset, its
// cameras fitted and each panel seen (view tessellation, screen ink) with its
// labels placed (figure/figure_drawlist.h). No GL: the raster and vector
// passes only draw that value (the golden and vector suites test them).
// Under the fuzzer's instrumentation an input's time is mostly label
// placement's pixel work (a long label tries up to 48 places).
#include <cstddef>
#include <cstdint>
#include <string>

#include "figure/figure_drawlist.h"
#include "fuzz_support.h"
#include "scene/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const geofig::typeset::Typesetter typesetter;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto doc = geofig::scene::parse_scene_text(text, geofig::fuzz::scratch_file("scene.yaml"));
    const int frame = doc.animation ? doc.animation->frame_count() / 2 : 0;
    const auto figure = geofig::scene::evaluate_scene(doc, {}, frame);
    (void)geofig::figure::figure_to_drawlist(figure, typesetter);
  } catch (const geofig::scene::SceneError&) {
  }
  return 0;
}
