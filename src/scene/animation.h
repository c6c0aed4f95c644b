// Animation of a scene: parameters that vary over a number of frames, in
// segments (each moving some parameters from one value to another with an
// easing, the others held), so a frame is the scene evaluated with that
// frame's parameter values.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/diagnostic.h"

namespace geofig::scene {

enum class Easing { linear, in_out, in, out };

struct Ramp {
  double from = 0, to = 0;
  Easing easing = Easing::linear;
};

struct Segment {
  int frames = 1;
  std::map<std::string, Ramp> params;  // those not named hold their value
};

struct Animation {
  double fps = 30;
  std::vector<Segment> segments;
  int frame_count() const;
  // The parameters at frame k (0-based). A ramp reaches `to` on its
  // segment's last frame; in a loop it stops one step short, so that the
  // frame after the last would be the first again (W2: theta_k = 2 pi k / 120).
  std::map<std::string, double> params_at(int k) const;
  bool loop = false;
};

// The frames of a shard: every frame k in [first, last] with k mod n == index.
std::vector<int> shard_frames(int first, int last, int index, int count);

double ease(Easing e, double t);

}  // namespace geofig::scene
