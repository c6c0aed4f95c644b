// Phase timings of a render for GEOFIG_PROFILE=1 (each phase ended by
// glFinish, so the time is the GPU's too); a no-op otherwise.
#pragma once

#include <chrono>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "render/gl_api.h"

namespace geofig::render {

class PhaseTimer {
 public:
  PhaseTimer(const GlApi& gl, std::vector<std::pair<std::string, double>>& out)
      : gl_(gl), out_(out), on_(std::getenv("GEOFIG_PROFILE") != nullptr), last_(std::chrono::steady_clock::now()) {}
  void mark(const char* phase) {
    if (!on_) return;
    gl_.Finish();
    const auto now = std::chrono::steady_clock::now();
    out_.emplace_back(phase, std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }

 private:
  const GlApi& gl_;
  std::vector<std::pair<std::string, double>>& out_;
  bool on_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace geofig::render
