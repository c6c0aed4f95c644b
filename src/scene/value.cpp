#include "scene/value.h"

namespace geofig::scene {

const char* type_name(const Value& v) {
  switch (v.index()) {
    case 0: return "a number";
    case 1: return "a vector";
    case 2: return "a matrix";
    case 4: return "a motion";
    case 5: return "a quaternion";
    default: return "a word";
  }
}

const Value* Record::field(const std::string& name) const {
  for (const auto& [k, v] : fields) {
    if (k == name) return &v;
  }
  return nullptr;
}

void Record::set(const std::string& name, Value v) {
  for (auto& [k, old] : fields) {
    if (k == name) {
      old = std::move(v);
      return;
    }
  }
  fields.emplace_back(name, std::move(v));
}

}  // namespace geofig::scene
