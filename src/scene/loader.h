// Loads a scene file into an evaluated Figure. Bad input of any kind throws
// SceneError with the file, line and column of the offending node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "scene/animation.h"
#include "scene/figure.h"

namespace geofig::scene {

// The largest image side llvmpipe renders (PLATFORM.md).
inline constexpr int kMaxImageSide = 16384;

// A parsed scene file: its YAML, its animation if it has one, and a digest
// of its text (PNG frames record it, so an interrupted batch can resume).
struct SceneDocument {
  std::string path;
  YAML::Node doc;
  std::optional<Animation> animation;
  std::string digest;
};

SceneDocument parse_scene(const std::string& path);
SceneDocument parse_scene_text(const std::string& text, const std::string& path);

// Evaluates a parsed scene: `params` override its own parameters; `frame` is
// the animation frame (for trails, which draw the frames up to it).
Figure evaluate_scene(const SceneDocument& scene, const std::map<std::string, double>& params = {}, int frame = 0);

// parse_scene then evaluate_scene.
Figure load_scene(const std::string& path, const std::map<std::string, double>& params = {});

// The same, from text (tests); `path` names it in messages and resolves files.
Figure load_scene_text(const std::string& text, const std::string& path, const std::map<std::string, double>& params = {});

}  // namespace geofig::scene
