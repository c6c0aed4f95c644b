#include "golden/objects.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace geofig::golden {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::unchanged: return "unchanged";
    case Verdict::moved: return "moved";
    case Verdict::changed: return "changed";
    case Verdict::missing: return "missing";
    case Verdict::added: return "new";
  }
  return "?";
}

std::string ObjectFinding::sentence() const {
  const std::string who = name.empty() ? "object #" + std::to_string(id) : name;
  switch (verdict) {
    case Verdict::unchanged: return who + " unchanged";
    case Verdict::missing: return who + " is missing (" + std::to_string(expected_pixels) + " pixels in the golden)";
    case Verdict::added: return who + " is new (" + std::to_string(actual_pixels) + " pixels)";
    case Verdict::moved:
      return who + " moved (" + std::to_string(shifted) + " of the " + std::to_string(either_pixels) +
             " pixels it covers in either image shifted)";
    case Verdict::changed:
      return who + " changed (" + std::to_string(real) + " of the " + std::to_string(either_pixels) +
             " pixels it covers in either image differ)";
  }
  return who;
}

long ObjectFinding::size() const {
  switch (verdict) {
    case Verdict::missing: return expected_pixels;
    case Verdict::added: return actual_pixels;
    default: return shifted + real;
  }
}

namespace {
std::string key_of(const std::string& name) { return name.substr(0, name.find(" (")); }

// actual ≈ s · expected + t for the centres of `fit` (indices into f).
struct ViewFit {
  double s = 1, tx = 0, ty = 0;
  double off(const ObjectFinding& o) const { return std::hypot(o.actual_x - (s * o.expected_x + tx), o.actual_y - (s * o.expected_y + ty)); }
};
ViewFit fit_view(const std::vector<ObjectFinding>& f, const std::vector<size_t>& fit) {
  ViewFit v;
  double ex = 0, ey = 0, ax = 0, ay = 0;
  for (size_t i : fit) ex += f[i].expected_x, ey += f[i].expected_y, ax += f[i].actual_x, ay += f[i].actual_y;
  const double n = double(fit.size());
  ex /= n, ey /= n, ax /= n, ay /= n;
  double num = 0, den = 0;
  for (size_t i : fit) {
    const double dx = f[i].expected_x - ex, dy = f[i].expected_y - ey;
    num += dx * (f[i].actual_x - ax) + dy * (f[i].actual_y - ay);
    den += dx * dx + dy * dy;
  }
  if (den > 0) v.s = num / den;
  v.tx = ax - v.s * ex;
  v.ty = ay - v.s * ey;
  return v;
}

void mark_moved_with_view(std::vector<ObjectFinding>& f) {
  constexpr double kNear = 2.0;  // px: where the view puts it, give or take its anti-aliasing
  std::vector<size_t> failing;  // in both images
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i].expected_pixels > 0 && f[i].actual_pixels > 0 && f[i].verdict != Verdict::unchanged) failing.push_back(i);
  }
  if (failing.size() < 3) return;
  const auto carried_by = [&](const ViewFit& v) {
    std::vector<size_t> in;
    for (size_t i : failing) {
      if (v.off(f[i]) <= kNear) in.push_back(i);
    }
    return in;
  };
  // Every two failing objects propose a view (the scale of their distance,
  // the shift of the first); the one that carries the most wins, refitted to them.
  std::vector<size_t> best;
  for (size_t p = 0; p < failing.size(); ++p) {
    for (size_t q = p + 1; q < failing.size(); ++q) {
      const ObjectFinding &i = f[failing[p]], &j = f[failing[q]];
      const double de = std::hypot(i.expected_x - j.expected_x, i.expected_y - j.expected_y);
      if (de < 10) continue;
      ViewFit v;
      v.s = std::hypot(i.actual_x - j.actual_x, i.actual_y - j.actual_y) / de;
      v.tx = i.actual_x - v.s * i.expected_x;
      v.ty = i.actual_y - v.s * i.expected_y;
      std::vector<size_t> in = carried_by(v);
      if (in.size() > best.size()) best = std::move(in);
    }
  }
  if (best.size() < 3) return;
  best = carried_by(fit_view(f, best));
  // The view moved: some object it carries is more than a pixel away from where it was.
  const bool moved = std::any_of(best.begin(), best.end(), [&](size_t i) {
    return std::hypot(f[i].actual_x - f[i].expected_x, f[i].actual_y - f[i].expected_y) > 1.0;
  });
  if (!moved || best.size() < 3) return;
  for (size_t i : best) f[i].with_view = true;
}
}  // namespace

std::vector<ObjectFinding> find_objects(const Comparison& c, const std::vector<uint32_t>& actual_ids,
                                        const std::map<int, std::string>& actual_names,
                                        const std::vector<uint32_t>& expected_ids,
                                        const std::map<int, std::string>& expected_names, const ObjectBudget& budget) {
  // Every object of either image gets a slot by its key; 0 is the paper.
  std::map<std::string, size_t> slot_of{{"", 0}};
  std::vector<ObjectFinding> slots(1);
  auto slot = [&](uint32_t id, const std::map<int, std::string>& names) -> size_t {
    if (id == 0) return 0;
    auto n = names.find(int(id));
    const std::string name = n == names.end() ? "object #" + std::to_string(id) : n->second;
    auto [it, fresh] = slot_of.emplace(key_of(name), slots.size());
    if (fresh) {
      ObjectFinding f;
      f.id = id;
      f.name = name;
      slots.push_back(f);
    }
    return it->second;
  };
  const bool have_expected = expected_ids.size() == actual_ids.size();
  const size_t width = size_t(std::max(c.width, 1));
  for (size_t i = 0; i < actual_ids.size() && i < c.classes.size(); ++i) {
    const size_t a = slot(actual_ids[i], actual_names);
    const size_t e = have_expected ? slot(expected_ids[i], expected_names) : a;
    const double x = double(i % width), y = double(i / width);
    slots[a].actual_pixels++;
    slots[a].actual_x += x;
    slots[a].actual_y += y;
    slots[e].expected_pixels++;
    slots[e].expected_x += x;
    slots[e].expected_y += y;
    slots[a].either_pixels++;
    if (e != a) slots[e].either_pixels++;
    const PixelClass k = c.classes[i];
    if (k == PixelClass::real || k == PixelClass::shift) {
      for (size_t s : {a, e}) {
        (k == PixelClass::real ? slots[s].real : slots[s].shifted)++;
        if (a == e) break;
      }
    }
  }
  std::vector<ObjectFinding> out;
  for (size_t i = 1; i < slots.size(); ++i) {
    ObjectFinding f = slots[i];
    const double cover = double(f.either_pixels);
    if (have_expected && f.expected_pixels > 0 && f.actual_pixels == 0) f.verdict = Verdict::missing;
    else if (have_expected && f.expected_pixels == 0 && f.actual_pixels > 0) f.verdict = Verdict::added;
    else if (f.real >= 3 && double(f.real) > budget.max_real_fraction * cover) f.verdict = Verdict::changed;
    else if (double(f.shifted) > budget.max_shift_fraction * cover) f.verdict = Verdict::moved;
    if (f.actual_pixels) f.actual_x /= double(f.actual_pixels), f.actual_y /= double(f.actual_pixels);
    if (f.expected_pixels) f.expected_x /= double(f.expected_pixels), f.expected_y /= double(f.expected_pixels);
    out.push_back(f);
  }
  if (have_expected) mark_moved_with_view(out);
  // A small edit that re-frames the view moves every object a little: the
  // object the edit was about is the one with the most changed pixels, so it
  // comes first, not wherever its id happens to fall.
  std::sort(out.begin(), out.end(), [](const ObjectFinding& x, const ObjectFinding& y) {
    const bool x_fails = x.verdict != Verdict::unchanged, y_fails = y.verdict != Verdict::unchanged;
    if (x_fails != y_fails) return x_fails;
    if (x.size() != y.size()) return x.size() > y.size();
    return x.name < y.name;
  });
  return out;
}

std::vector<std::string> finding_sentences(const std::vector<ObjectFinding>& findings) {
  const auto moved = std::count_if(findings.begin(), findings.end(), [](const ObjectFinding& f) { return f.with_view; });
  const bool view_changed = moved > 0;
  std::vector<std::string> out;
  std::string moved_with_view;
  int named = 0;
  for (const ObjectFinding& f : findings) {
    if (f.verdict == Verdict::unchanged) continue;
    if (!f.with_view) {
      out.push_back(f.sentence());
      continue;
    }
    // The largest first (find_objects' order); three named, the rest counted.
    if (named < 3) moved_with_view += (named ? ", " : "") + key_of(f.name.empty() ? "object #" + std::to_string(f.id) : f.name);
    else if (named == 3) moved_with_view += ", …";
    ++named;
  }
  if (view_changed) {
    out.push_back("the view changed: " + std::to_string(moved) + " objects moved with it (" + moved_with_view + ")");
  }
  return out;
}

std::map<int, std::string> read_names(const std::filesystem::path& path) {
  std::map<int, std::string> names;
  std::ifstream in(path);
  int id;
  std::string name;
  while (in >> id && std::getline(in, name)) names[id] = name.substr(name.find_first_not_of(' '));
  return names;
}

void write_names(const std::filesystem::path& path, const std::map<int, std::string>& names) {
  std::ofstream out(path);
  for (const auto& [id, name] : names) out << id << " " << name << "\n";
}

Pixels ids_to_pixels(const std::vector<uint32_t>& ids, int width, int height) {
  Pixels p;
  p.width = width;
  p.height = height;
  p.rgba.resize(ids.size() * 4);
  for (size_t i = 0; i < ids.size(); ++i) {
    p.rgba[4 * i] = uint8_t(ids[i] & 255u);
    p.rgba[4 * i + 1] = uint8_t((ids[i] >> 8) & 255u);
    p.rgba[4 * i + 2] = uint8_t((ids[i] >> 16) & 255u);
    p.rgba[4 * i + 3] = 255;
  }
  return p;
}

std::vector<uint32_t> pixels_to_ids(const Pixels& p) {
  std::vector<uint32_t> ids(size_t(p.width) * size_t(p.height));
  for (size_t i = 0; i < ids.size(); ++i) {
    ids[i] = uint32_t(p.rgba[4 * i]) | uint32_t(p.rgba[4 * i + 1]) << 8 | uint32_t(p.rgba[4 * i + 2]) << 16;
  }
  return ids;
}

}  // namespace geofig::golden
