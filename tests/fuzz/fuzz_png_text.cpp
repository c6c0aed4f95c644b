// Fuzz target: reading a PNG file that may be anything (animate's resume
// check reads every frame it finds in the output folder). The same reader as
// check_png_file, on the bytes in memory, so the fuzzer needs no file system.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "render/png.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  (void)geofig::render::check_png_stream(in, size);
  return 0;
}
