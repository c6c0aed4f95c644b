// Fuzz target: reading a PNG file that may be anything (animate's resume
// check reads every frame it finds in the output folder).
#include <cstddef>
#include <cstdint>
#include <fstream>

#include "fuzz_support.h"
#include "render/png.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = geofig::fuzz::scratch_file("frame.png");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  (void)geofig::render::check_png_file(path);
  return 0;
}
