#include "golden/objects.h"

#include <algorithm>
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
  for (size_t i = 0; i < actual_ids.size() && i < c.classes.size(); ++i) {
    const size_t a = slot(actual_ids[i], actual_names);
    const size_t e = have_expected ? slot(expected_ids[i], expected_names) : a;
    slots[a].actual_pixels++;
    slots[e].expected_pixels++;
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
    out.push_back(f);
  }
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
