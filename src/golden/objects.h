// Per-object findings: with an object-id image for the actual render (and,
// when the golden has one, for the expected), every changed pixel is blamed
// on the objects drawn there, and each object is judged against its own
// coverage, so a vanished thin line fails even at 0.05 % of the image.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "golden/compare.h"

namespace geofig::golden {

enum class Verdict { unchanged, moved, changed, missing, added };
const char* to_string(Verdict v);

struct ObjectFinding {
  uint32_t id = 0;
  std::string name;
  long expected_pixels = 0, actual_pixels = 0;
  long either_pixels = 0;  // where it is in the golden, the render or both: its changed pixels are among these
  long shifted = 0, real = 0;
  Verdict verdict = Verdict::unchanged;
  // Where its pixels are on average, in the golden and the render (when it is in both).
  double expected_x = 0, expected_y = 0, actual_x = 0, actual_y = 0;
  // It changed only as the whole view did (see find_objects).
  bool with_view = false;
  std::string sentence() const;  // "beta.b2 moved (38 of the 52 pixels it covers in either image shifted)"
  // How large the finding is, in the pixels its sentence counts: a missing
  // object's in the golden, a new one's in the render, else those that shifted or differ.
  long size() const;
};

// Budgets relative to each object's own coverage, in one place.
struct ObjectBudget {
  double max_shift_fraction = 0.25;  // more of its pixels shifted than this: it moved
  double max_real_fraction = 0.02;   // more changed than this (and at least 3 pixels): it changed
};

// The budget of a vector raster's objects, named by the PNG's object map (one
// plan draws both): a shift there is what another rasterizer's anti-aliasing
// looks like (compare_vector), so no object "moves"; one fails where more of
// its pixels are real than the thresholds' vector_object_real_fraction.
inline ObjectBudget vector_object_budget(const Thresholds& t) { return ObjectBudget{1.0, t.vector_object_real_fraction}; }

// Objects are matched between the two images by their names' keys (the
// part before " (at …)": an item's kind and ordinal, or a label's text), so
// ids renumbered by an edit elsewhere still match. `expected_ids` may be
// empty (a golden without an id image): then only the actual objects are known.
// A view re-framed by an edit (`fit: content`) is told from the edit itself:
// the centres of the failing objects in the golden and the render are fitted
// by one scaling and shift of the image (the one that carries most of them
// within 2 px, refitted to those); where it carries at least 3 and the view
// did move, they are `with_view`.
// The findings come in the order a reader needs them: those that fail first,
// the largest first (by size()), then by name; the unchanged after them.
std::vector<ObjectFinding> find_objects(const Comparison& c, const std::vector<uint32_t>& actual_ids,
                                        const std::map<int, std::string>& actual_names,
                                        const std::vector<uint32_t>& expected_ids,
                                        const std::map<int, std::string>& expected_names, const ObjectBudget& budget = {});

// The failing findings in sentences, as a reader takes them in: those that
// moved with a re-framed view are one finding, "the view changed: 8 objects
// moved with it (a, b, c, …)", after the findings that are the edit itself.
std::vector<std::string> finding_sentences(const std::vector<ObjectFinding>& findings);

// The names of a golden's objects, one "id name" per line.
std::map<int, std::string> read_names(const std::filesystem::path& path);
void write_names(const std::filesystem::path& path, const std::map<int, std::string>& names);

// Object ids as an RGB image (id = r + 256 g + 65536 b) and back.
Pixels ids_to_pixels(const std::vector<uint32_t>& ids, int width, int height);
std::vector<uint32_t> pixels_to_ids(const Pixels& p);

}  // namespace geofig::golden
