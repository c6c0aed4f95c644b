// Loads a scene file into an evaluated Figure. Bad input of any kind throws
// SceneError with the file, line and column of the offending node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>
#include <string>
#include <string_view>

#include "base/digest.h"
#include "base/limits.h"
#include "scene/animation.h"
#include "scene/figure.h"

namespace geofig::scene {

// The points of the trails computed so far, by frame: frame k of an animation
// draws each trail through frames 0..k, and evaluating every earlier frame
// again at every frame would cost frames squared. Kept for one set of
// parameter overrides (a different set starts it afresh).
struct TrailCache {
  std::map<std::string, double> overrides;
  std::map<size_t, std::vector<Vec3>> points;  // by the byte offset of the trail's point node
};

// A parsed scene file: its YAML, its animation if it has one, and a digest
// of its text (PNG frames record it, so an interrupted batch can resume).
struct SceneDocument {
  std::string path;
  YAML::Node doc;
  std::optional<Animation> animation;
  std::string digest;
  int steps = 0;  // figure: {steps: N}, the pages of a build; 0: none
  std::shared_ptr<TrailCache> trails = std::make_shared<TrailCache>();  // filled as frames are evaluated
};

SceneDocument parse_scene(const std::string& path);

SceneDocument parse_scene_text(const std::string& text, const std::string& path);

// Evaluates a parsed scene: `params` override its own parameters; `frame` is
// the animation frame (for trails, which draw the frames up to it); `step`
// the step of a build (1..scene.steps; 0: its last, everything revealed).
Figure evaluate_scene(const SceneDocument& scene, const std::map<std::string, double>& params = {}, int frame = 0,
                      int step = 0);

// The same for a scene that may have no draw: one that only computes, for
// `geofig inspect` (a draw or panels it has are evaluated, and checked, too).
Figure evaluate_scene_objects(const SceneDocument& scene);

// parse_scene then evaluate_scene.
Figure load_scene(const std::string& path, const std::map<std::string, double>& params = {});

// The same, from text (tests); `path` names it in messages and resolves files.
Figure load_scene_text(const std::string& text, const std::string& path, const std::map<std::string, double>& params = {});

}  // namespace geofig::scene
