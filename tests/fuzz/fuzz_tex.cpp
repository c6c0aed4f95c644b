// Fuzz target: the TeX parser, layout and rasterizer of labels. Any input
// must give a bitmap or a TypesetError, in bounded time and memory.
#include <cstddef>
#include <cstdint>
#include <string>

#include "typeset/typesetter.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const geofig::typeset::Typesetter typesetter;
  const std::string label(reinterpret_cast<const char*>(data), size);
  (void)typesetter.typeset(label, 11, 150);
  return 0;
}
