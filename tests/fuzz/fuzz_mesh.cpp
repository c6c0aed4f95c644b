// Fuzz target: mesh files through assimp and geofig's checks. The first byte
// chooses the format (by extension, as a user's file would); the rest is the
// file. Any input must give a mesh or a std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>

#include "figure/mesh_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".stl", ".ply", ".off"};
  const std::string path = geofig::fuzz::scratch_file(std::string("mesh") + kExtensions[data[0] % 4]);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  try {
    (void)geofig::figure::load_mesh_file(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
