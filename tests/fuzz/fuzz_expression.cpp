// Fuzz target: the expression evaluator, with a parameter, a vector, a basis
// and a rotation in scope. Any input must end in a value or a SceneError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/expression.h"
#include "scene/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geofig::scene;
  static const Environment env = [] {
    const Figure f = load_scene_text(
        "params: {t: 0.5}\nlet:\n  v: {vector: [1, 2, 3]}\n  b: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}\n"
        "  R: {rotation: {axis: [0, 0, 1], angle: t}}\ndraw: [{point: origin}]\n",
        "fuzz.yaml");
    Environment e;
    e.params["t"] = 0.5;
    for (const auto& [name, record] : f.objects) e.objects[name] = record;
    return e;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)evaluate(text, env, Position{"fuzz.yaml", 1, 1});
  } catch (const SceneError&) {
  }
  return 0;
}
