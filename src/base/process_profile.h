// GEOFIG_PROFILE=1's account of the whole process, beside each figure's own
// phases: what a one-figure run spends outside them — the start-up before
// main (the dynamic loader relocating every library), loading the GL library
// (libOSMesa pulls in LLVM, whose relocations alone take tens of
// milliseconds), creating the context, compiling the programs, loading the
// fonts, encoding and writing the PNGs (on the writer's thread) — so that
// "the figure took 60 ms but the process 250" has its answer on stderr.
// Phases add up by name (W2's 120 encodes are one line with their count);
// a no-op, one getenv at start, without GEOFIG_PROFILE.
#pragma once

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace geofig::base {

class ProcessProfile {
 public:
  // The one profile of this process; its first call (main's first line)
  // fixes "since main" and reads the CPU time spent before it.
  static ProcessProfile& get() {
    static ProcessProfile profile;
    return profile;
  }
  bool on() const { return on_; }

  // `ms` more for `phase` (thread-safe: the PNG writer adds from its thread).
  void add(const std::string& phase, double ms) {
    if (!on_) return;
    std::lock_guard lock(mutex_);
    for (Phase& p : phases_) {
      if (p.name == phase) {
        p.ms += ms;
        ++p.count;
        return;
      }
    }
    phases_.push_back({phase, ms, 1});
  }

  // One line: the CPU time before main, each phase (with its count where it
  // ran more than once), and the wall and CPU time (all threads) since main.
  std::string summary() const {
    std::lock_guard lock(mutex_);
    std::string s = "before main " + ms_text(cpu_before_main_ms_) + " cpu";
    for (const Phase& p : phases_) {
      s += ", " + p.name + " " + ms_text(p.ms) + (p.count > 1 ? " (" + std::to_string(p.count) + "x)" : "");
    }
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - main_).count();
    return s + "; since main " + ms_text(wall) + " wall, process " + ms_text(process_cpu_ms()) + " cpu";
  }

  // Prints the summary as `geofig COMMAND: process profile: …` when profiling.
  void print(const char* command) const {
    if (on_) std::fprintf(stderr, "geofig %s: process profile: %s\n", command, summary().c_str());
  }

 private:
  struct Phase {
    std::string name;
    double ms;
    int count;
  };
  ProcessProfile()
      : on_(std::getenv("GEOFIG_PROFILE") != nullptr),
        main_(std::chrono::steady_clock::now()),
        cpu_before_main_ms_(process_cpu_ms()) {}
  // CPU time of every thread of the process so far.
  static double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
  }
  static std::string ms_text(double ms) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f ms", ms);
    return b;
  }

  bool on_;
  std::chrono::steady_clock::time_point main_;
  double cpu_before_main_ms_;
  mutable std::mutex mutex_;
  std::vector<Phase> phases_;
};

// Adds the wall time from its construction to `stop()` (or its destruction)
// to `phase`; `stop()` times what must outlive the scope, as the fonts.
class ProfiledPhase {
 public:
  explicit ProfiledPhase(std::string phase) : phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ~ProfiledPhase() { stop(); }
  void stop() {
    if (stopped_) return;
    stopped_ = true;
    ProcessProfile::get().add(phase_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
  }
  ProfiledPhase(const ProfiledPhase&) = delete;
  ProfiledPhase& operator=(const ProfiledPhase&) = delete;

 private:
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
  bool stopped_ = false;
};

}  // namespace geofig::base
