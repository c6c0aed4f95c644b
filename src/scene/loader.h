// Loads a scene file into an evaluated Figure. Bad input of any kind throws
// SceneError with the file, line and column of the offending node.
#pragma once

#include <string>

#include "scene/figure.h"

namespace geofig::scene {

// The largest image side llvmpipe renders (PLATFORM.md).
inline constexpr int kMaxImageSide = 16384;

// `params` override the scene's own parameters (animation frames, tests).
Figure load_scene(const std::string& path, const std::map<std::string, double>& params = {});

// The same, from text (tests); `path` names it in messages and resolves files.
Figure load_scene_text(const std::string& text, const std::string& path, const std::map<std::string, double>& params = {});

}  // namespace geofig::scene
