#include "draw/dash_switch.h"

#include <algorithm>

namespace geofig::draw {

namespace {

// The interval of the pattern that arc length `s` lies in (a point on the
// boundary belongs to the interval after it), on the path.
struct PatternInterval {
  double from, length;
  bool on;
};

PatternInterval interval_at(double s, const std::vector<double>& dash, double period) {
  double m = std::fmod(s, period);
  if (m < 0) m += period;
  double lo = 0;
  for (size_t i = 0; i < dash.size(); ++i) {
    if (m < lo + dash[i] || i + 1 == dash.size()) return {s - m + lo, dash[i], i % 2 == 0};
    lo += dash[i];
  }
  return {s - m, dash.empty() ? 0 : dash[0], true};
}

}  // namespace

CleanDashedRun clean_dash_switches(const ArcSpan& run, const std::vector<double>& dash, bool switch_at_start,
                                   bool switch_at_end) {
  CleanDashedRun out{run, {}};
  double period = 0;
  for (double d : dash) period += d;
  if (dash.empty() || dash[0] <= 0 || period <= 0 || run.empty()) return out;
  // The interval a switch cuts, the part of it inside the run decides it.
  const auto decide = [&](const PatternInterval& iv, bool at_start) {
    const ArcSpan inside{std::max(iv.from, run.from), std::min(iv.from + iv.length, run.to)};
    if (inside.empty()) return;
    if (switch_at_start && switch_at_end && iv.from < run.from && iv.from + iv.length > run.to) {
      // The whole run inside one dash or gap (a line passing behind a thin
      // edge): gap, never ink that would read as the line passing in front.
      if (iv.on) out.dashed = {run.to, run.from};
      return;
    }
    if (2 * (inside.to - inside.from) >= iv.length) return;
    if (iv.on) {
      // Less than half a dash: left out, the run's pattern begins or ends past it.
      if (at_start) out.dashed.from = std::max(out.dashed.from, iv.from + iv.length);
      else out.dashed.to = std::min(out.dashed.to, iv.from);
    } else {
      // Less than half a gap: inked, once where one interval holds both switches.
      for (const ArcSpan& s : out.solid) {
        if (s.from == inside.from && s.to == inside.to) return;
      }
      out.solid.push_back(inside);
    }
  };
  if (switch_at_start) decide(interval_at(run.from, dash, period), true);
  if (switch_at_end) {
    // The interval the run's end lies in: the one the end closes.
    PatternInterval iv = interval_at(run.to, dash, period);
    if (iv.from >= run.to) iv = interval_at(std::nextafter(run.to, run.from), dash, period);
    decide(iv, false);
  }
  return out;
}

}  // namespace geofig::draw
