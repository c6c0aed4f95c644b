#include "render/ink_stages.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace geofig::render {

namespace {

// Primitives that share one coverage: those of one item drawn in one colour.
using ItemKey = std::tuple<int, float, float, float, float>;
ItemKey item_key(const InkPrimitive& p) { return {p.item, p.color.r, p.color.g, p.color.b, p.color.a}; }

// Primitives drawn as one: the first one and those of its item that join it.
struct Unit {
  std::vector<size_t> primitives;
  PixelRect box;
  size_t quads = 0;
};

// Whether two primitives can put ink on one pixel: some quad of each meets
// one of the other's (their boxes first, which settles most).
bool primitives_meet(const InkPrimitive& a, const InkPrimitive& b) {
  if (!a.box.overlaps(b.box)) return false;
  for (const PixelRect& qa : a.quad_boxes) {
    if (!qa.overlaps(b.box)) continue;
    for (const PixelRect& qb : b.quad_boxes)
      if (qa.overlaps(qb)) return true;
  }
  return false;
}

// The units in the order of their first primitives. A later primitive of the
// item joins the unit only where no primitive passed over on the way (drawn
// between them in painter's order) meets it: moving it earlier then changes
// nothing but its overlap with its own item.
std::vector<Unit> units_of(const std::vector<InkPrimitive>& prims) {
  std::map<ItemKey, size_t> left;  // of each item, the primitives not yet in a unit
  for (const InkPrimitive& p : prims) ++left[item_key(p)];
  std::vector<bool> done(prims.size(), false);
  std::vector<Unit> units;
  for (size_t k = 0; k < prims.size(); ++k) {
    if (done[k]) continue;
    const ItemKey key = item_key(prims[k]);
    Unit u;
    const auto take = [&](size_t j) {
      u.primitives.push_back(j);
      u.box.add(prims[j].box);
      u.quads += prims[j].quads();
      done[j] = true;
      --left[key];
    };
    take(k);
    std::vector<size_t> between;  // the primitives passed over
    for (size_t j = k + 1; j < prims.size() && left[key] > 0; ++j) {
      if (done[j]) continue;
      const bool meets_between =
          std::any_of(between.begin(), between.end(), [&](size_t b) { return primitives_meet(prims[b], prims[j]); });
      if (item_key(prims[j]) == key && !meets_between) take(j);
      else between.push_back(j);
    }
    units.push_back(std::move(u));
  }
  return units;
}

}  // namespace

InkSchedule schedule_ink(const std::vector<InkVertex>& vertices, const std::vector<InkPrimitive>& prims) {
  struct Stage {
    bool one_coverage;
    std::vector<size_t> units;
  };
  const std::vector<Unit> units = units_of(prims);
  std::vector<Stage> stages;
  for (size_t u = 0; u < units.size(); ++u) {
    const Unit& unit = units[u];
    // Only what draws more than one quad can overlap itself.
    const bool one_coverage = unit.quads > 1;
    // The earliest stage it may go to: past every stage holding ink it meets;
    // into that one itself when both draw directly, after that ink.
    size_t earliest = 0;
    for (size_t s = stages.size(); s-- > 0;) {
      const bool meets = std::any_of(stages[s].units.begin(), stages[s].units.end(),
                                     [&](size_t v) { return units[v].box.overlaps(unit.box); });
      if (!meets) continue;
      earliest = (!one_coverage && !stages[s].one_coverage) ? s : s + 1;
      break;
    }
    size_t s = earliest;
    while (s < stages.size() && stages[s].one_coverage != one_coverage) ++s;
    if (s == stages.size()) stages.push_back({one_coverage, {}});
    stages[s].units.push_back(u);
  }
  InkSchedule out;
  out.vertices.reserve(vertices.size());
  for (const Stage& s : stages) {
    InkStage stage;
    stage.begin = out.vertices.size();
    stage.one_coverage = s.one_coverage;
    for (const size_t u : s.units) {
      for (const size_t p : units[u].primitives)
        out.vertices.insert(out.vertices.end(), vertices.begin() + long(prims[p].begin), vertices.begin() + long(prims[p].end));
      if (s.one_coverage) stage.boxes.push_back(units[u].box);
    }
    stage.end = out.vertices.size();
    out.stages.push_back(std::move(stage));
  }
  return out;
}

}  // namespace geofig::render
