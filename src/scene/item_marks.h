// What the item readers share: the options every item may carry and the helpers
// that turn them into marks. Internal to geofig::scene (items.cpp and the files
// of the families drawn as a whole).
#pragma once

#include <initializer_list>
#include <numbers>
#include <optional>
#include <vector>

#include "scene/figure.h"
#include "scene/yaml_access.h"

namespace geofig::scene::item_marks {

inline constexpr double kPi = std::numbers::pi;

// The options every item may carry, besides its kind.
struct Common {
  Color color{0, 0, 0, 1};
  bool has_color = false;
  std::optional<LabelSpec> label;
  std::vector<LabelSpec> labels;
  Placement placement = Placement::automatic;
  std::optional<HiddenStyle> hidden;
  bool hidden_behind_all = false;  // hidden style behind translucent surfaces too
  std::optional<float> width;
  bool dashed = false;
  bool cone = false;
  std::optional<double> opacity;
  bool outline = true;
  bool hollow = false;
  std::optional<float> radius_pt;
  std::optional<YAML::Node> label_at;  // `label_at`, read by the kinds that take it (label_along, plane_label_anchor)
  std::string name;  // `name:`, what reports and lint call the item's marks (empty: by kind and number)
};

Color with_alpha(Color c, double a);
// The dash pattern of a `dashed: true` item (empty: solid).
std::vector<float> dash_of(const Common& c);
ArrowMark arrow(const Vec3& from, const Vec3& to, const Common& c, const StyleSpec& s, std::optional<LabelSpec> label);
LineMark line(std::vector<Vec3> pts, const Common& c, const StyleSpec& s);
// The lines of a path of points, broken where successive points are farther
// apart than `jump` (across an identified boundary of a diagram, say);
// without its label.
void add_broken_path(const std::vector<Vec3>& pts, double jump, const Common& c, const StyleSpec& s, PanelSpec& panel);
// The square of a right-angle mark at `at` between the directions u and v
// (non-zero), its sides `size` long, drawn hidden or seen as a whole.
LineMark right_angle_mark(const Vec3& at, const Vec3& u, const Vec3& v, double size, const Common& c, const StyleSpec& s);
// `heads: [0.5]` of a line item, fractions of its length in (0, 1], onto the
// lines it drew (several for a path broken at jumps, shared by their lengths):
// a head inside a line at each fraction below 1, at the end for 1.
void add_heads(const Reader& r, const YAML::Node& item, std::vector<LineMark>& lines, size_t first);
TextMark text_mark(const Vec3& at, LabelSpec label, Color color);
LabelSpec default_label(const std::string& tex, Placement p);
// Where along an item drawn as a path its label stands, by `label_at`: its
// start, its middle or its end (`tip`), or at a number, which each kind reads
// as its own parameter (a fraction of the length, a line's t, a curve's variable).
enum class Along { unset, start, middle, end, number };
struct LabelAlong {
  Along where = Along::unset;
  double number = 0;
};
LabelAlong label_along(const Reader& r, const Common& c);
// `label_at`'s number as a fraction of a length, refused outside [0, 1].
double fraction_of(const Reader& r, const Common& c, const LabelAlong& along);
// The point `fraction` (0 to 1) of a path's length from its start.
Vec3 point_along(const std::vector<Vec3>& pts, double fraction);
// An arrow's label anchor: unset (or `end`): at the tip, beyond it; else its
// start, its middle or a fraction of the way to the tip.
std::optional<Vec3> arrow_label_anchor(const Reader& r, const Common& c, const Vec3& from, const Vec3& to);
// A path's: unset or `middle`, its middle point; its ends; a fraction of its length.
std::optional<Vec3> path_label_anchor(const Reader& r, const Common& c, const std::vector<Vec3>& pts);

// `count` vectors from a YAML list, refused otherwise.
std::vector<Vec3> vectors_of(const Reader& r, const YAML::Node& n, size_t count, const char* what);
// A motion: the name of one, or an expression (`m^k`, `m2 * inverse(m1)`).
Motion motion_of(const Reader& r, const YAML::Node& n);
// The object a reference names, refused unless it is of one of these kinds.
const Record& record_of(const Reader& r, const YAML::Node& n, std::initializer_list<const char*> kinds);

// The families drawn as a whole, each in its own file.
void rotation_space(Reader& r, const YAML::Node& spec, const Common& c, const StyleSpec& s, PanelSpec& panel);
void axis_of_motion(Reader& r, const YAML::Node& n, const Common& c, const StyleSpec& s, PanelSpec& panel);

}  // namespace geofig::scene::item_marks
