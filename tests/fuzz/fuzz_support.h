// What the fuzz targets share: a scratch folder of this process's own, for
// inputs that must be files (PNG frames, meshes) or that name files (scenes).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace geofig::fuzz {

inline std::string scratch_file(const std::string& name) {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("geofig-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return (dir / name).string();
}

}  // namespace geofig::fuzz
