#include "scene/items.h"

#include <algorithm>
#include <cctype>

#include "scene/item_kind.h"
#include "scene/item_marks.h"
#include "scene/step_range.h"

namespace geofig::scene {

using namespace item_marks;

const std::vector<ItemKind>& item_kind_table() {
  static const std::vector<ItemKind> table = [] {
    std::vector<ItemKind> all;
    for (auto family : {mark_kinds, surface_kinds, basis_kinds, data_kinds, rotation_kinds, robot_kinds, measure_kinds}) {
      for (ItemKind& k : family()) all.push_back(std::move(k));
    }
    return all;
  }();
  return table;
}

const ItemKind* find_item_kind(const std::string& name) {
  for (const ItemKind& k : item_kind_table()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

const std::vector<std::string>& item_kinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ItemKind& k : item_kind_table()) n.emplace_back(k.name);
    return n;
  }();
  return names;
}

namespace {

const std::initializer_list<const char*> kCommonKeys = {"color", "placement", "hidden", "width", "dashed", "style",
                                                         "opacity", "outline", "hidden_behind", "name", "show", "hide", "when"};
// Options of the marks an item may draw, read with the common ones but taken
// only by the kinds that list them among their keys: another kind would drop
// them without a word, so there they are refused.
const std::initializer_list<const char*> kMarkKeys = {"label", "labels", "label_at", "hollow", "radius"};

bool listed(const std::string& key, const std::vector<const char*>& keys) {
  return std::any_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; });
}

// "a sphere cannot use 'label' (it is for vector, arrow, …)", the kinds from the table.
[[noreturn]] void refuse_mark_key(const Reader& r, const YAML::Node& key, const std::string& kind) {
  std::string takers;
  for (const ItemKind& k : item_kind_table()) {
    if (listed(key.Scalar(), k.keys)) takers += (takers.empty() ? "" : ", ") + std::string(k.name);
  }
  const bool vowel = std::string("aeiou").find(kind[0]) != std::string::npos;
  r.fail(key, std::string(vowel ? "an " : "a ") + kind + " cannot use '" + key.Scalar() + "' (it is for " + takers + ")");
}

// The options of a label itself (`label: {text, size}`), written beside it
// instead of inside: named as such, not taken for a kind or a field of the item.
bool label_option_beside_label(const YAML::Node& item, const std::string& key) {
  return item["label"] && (key == "size" || key == "text");
}

[[noreturn]] void refuse_label_option_beside(const Reader& r, const YAML::Node& key) {
  r.fail(key, "'" + key.Scalar() + "' is an option of the label, written inside it: label: {text: '...', " +
                  key.Scalar() + ": ...}");
}

Common read_common(Reader& r, const YAML::Node& item, const StyleSpec& s) {
  Common c;
  if (item["color"]) {
    c.color = r.color(item["color"]);
    c.has_color = true;
  }
  if (item["placement"]) c.placement = r.placement(item["placement"]);
  if (item["label"]) c.label = r.label(item["label"], c.placement);
  if (item["labels"]) {
    if (!item["labels"].IsSequence()) r.fail(item["labels"], "labels is a list");
    for (const auto& l : item["labels"]) c.labels.push_back(r.label(l, c.placement));
  }
  if (item["hidden"]) c.hidden = r.hidden(item["hidden"]);
  else c.hidden = s.hidden;  // the style's, for every item that gives none
  if (item["hidden_behind"]) {
    const std::string w = r.word(item["hidden_behind"]);
    if (w != "opaque" && w != "all") {
      r.fail(item["hidden_behind"], "hidden_behind is opaque (the hidden style behind opaque surfaces only) or all "
                                    "(behind translucent ones too)");
    }
    c.hidden_behind_all = w == "all";
  }
  if (item["width"]) c.width = float(r.number(item["width"]));
  if (item["dashed"]) c.dashed = r.boolean(item["dashed"]);
  if (item["style"]) {
    const std::string look = r.word(item["style"]);
    if (look != "flat" && look != "cone") r.fail(item["style"], "style must be flat (line art) or cone (shaded 3D)");
    c.cone = look == "cone";
  }
  if (item["opacity"]) {
    c.opacity = r.number(item["opacity"]);
    if (*c.opacity < 0 || *c.opacity > 1) r.fail(item["opacity"], "opacity is between 0 and 1");
  }
  if (item["outline"]) c.outline = r.boolean(item["outline"]);
  if (item["hollow"]) c.hollow = r.boolean(item["hollow"]);
  if (item["radius"]) c.radius_pt = float(r.number(item["radius"]));
  if (item["label_at"]) c.label_at = item["label_at"];
  if (item["name"]) {
    // A key in check's findings (matched between golden and render up to
    // " (") and in lint's warnings: one word, so it reads as a name there.
    c.name = r.word(item["name"]);
    const auto letter = [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)) || ch == '_'; };
    const bool word = !c.name.empty() && letter(c.name[0]) &&
                      std::all_of(c.name.begin(), c.name.end(), [&](char ch) {
                        return letter(ch) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '\'';
                      });
    if (!word) r.fail(item["name"], "name is one word: a letter or _, then letters, digits, _, - or '");
  }
  return c;
}

}  // namespace

namespace {
// Builds the item's marks; its kind and common options come back in `kind_out` and `c_out`.
void add_item_marks(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure,
                    std::string& kind_out, Common& c_out);
}  // namespace

void add_item(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure) {
  // Not in this step of the build: nothing of it is drawn, so it hides nothing either.
  if (item.IsMap() && !item_shown_at_step(r, item, figure.steps, figure.step)) return;
  // `when: COND`: drawn only where COND is not 0 (a comparison of a loop's
  // value, an animation's parameter or a step's): nothing else of the item
  // is read where it is not drawn, so it may divide by k where k = 0.
  if (item.IsMap() && item["when"] && r.number(item["when"]) == 0.0) return;
  // The marks this item makes are those past these sizes of the panel's lists.
  const size_t arrows = panel.arrows.size(), points = panel.points.size(), lines = panel.lines.size(),
               surfaces = panel.surfaces.size(), meshes = panel.meshes.size(), texts = panel.texts.size();
  std::string kind;
  Common c;
  add_item_marks(r, item, s, panel, figure, kind, c);
  // `hidden_behind: all`: the hidden style behind translucent surfaces too.
  if (c.hidden_behind_all) {
    for (size_t i = arrows; i < panel.arrows.size(); ++i) panel.arrows[i].hidden_behind_translucent = true;
    for (size_t i = points; i < panel.points.size(); ++i) panel.points[i].hidden_behind_translucent = true;
    for (size_t i = lines; i < panel.lines.size(); ++i) panel.lines[i].hidden_behind_translucent = true;
  }
  // `opacity` of an item of line art fades all it draws, labels included (an
  // item that draws a surface uses it for the surface); the meshes it reads
  // from files (a mesh's, a robot's links) turn to glass by it.
  if (c.opacity && panel.surfaces.size() == surfaces) {
    const float o = float(*c.opacity);
    for (size_t i = meshes; i < panel.meshes.size(); ++i) panel.meshes[i].color.a *= o;
    for (size_t i = arrows; i < panel.arrows.size(); ++i) panel.arrows[i].color.a *= o;
    for (size_t i = points; i < panel.points.size(); ++i) panel.points[i].color.a *= o;
    for (size_t i = lines; i < panel.lines.size(); ++i) panel.lines[i].color.a *= o;
    for (size_t i = texts; i < panel.texts.size(); ++i) panel.texts[i].color.a *= o;
  }
  const Position p = r.at(item);
  const std::string source = kind + " at " + p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
  // An item that draws a named object (`basis: beta_star`) names its marks
  // after it, so a report can say "beta_star.b2 moved": each arrow or point by
  // the object's field it shows, else by the object and the mark's number.
  const YAML::Node spec = kind.empty() ? YAML::Node() : item[kind];
  const Record* object = nullptr;
  std::string object_name;
  if (spec && spec.IsScalar()) {
    object_name = spec.Scalar();
    if (auto it = r.env().objects.find(object_name); it != r.env().objects.end()) object = &it->second;
  }
  auto field_at = [&](const Vec3& v) -> std::string {
    for (const auto& [field, value] : object->fields) {
      const Value in_space = embedded(value);
      if (const Vec3* f = std::get_if<Vec3>(&in_space); f && (*f - v).norm() <= 1e-12 * std::max(1.0, f->norm())) return field;
    }
    return "";
  };
  const size_t made = panel.arrows.size() - arrows + panel.points.size() - points + panel.lines.size() - lines +
                      panel.surfaces.size() - surfaces + panel.meshes.size() - meshes + panel.texts.size() - texts;
  // `name:` names them so instead, the object's fields still naming its parts.
  // One scheme for every part: NAME.PART, the part the field it shows or,
  // showing none, its kind and number (`E.b3`, `E.arrow2`); a second item of
  // the same name adds ` #2` to the whole (`E.b3 #2`, figure/figure_drawlist).
  const std::string& named = c.name.empty() ? object_name : c.name;
  auto tag = [&](auto& marks, size_t from, const char* what, auto shown) {
    for (size_t i = from; i < marks.size(); ++i) {
      marks[i].source = source;
      if (!object && c.name.empty()) continue;
      const std::string field = object ? shown(marks[i]) : "";
      marks[i].name = !field.empty() ? named + "." + field
                      : made == 1    ? named
                                     : named + "." + what + std::to_string(i - from + 1);
    }
  };
  const auto none = [](const auto&) { return std::string(); };
  tag(panel.arrows, arrows, "arrow", [&](const ArrowMark& a) {
    const std::string by_vector = field_at(a.to - a.from);
    return by_vector.empty() ? field_at(a.to) : by_vector;
  });
  tag(panel.points, points, "point", [&](const PointMark& m) { return field_at(m.at); });
  tag(panel.lines, lines, "line", none);
  tag(panel.surfaces, surfaces, "surface", none);
  tag(panel.meshes, meshes, "mesh", none);
  tag(panel.texts, texts, "text", none);
}

namespace {

void add_item_marks(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure,
                    std::string& kind_out, Common& c_out) {
  if (!item.IsMap() || item.size() == 0) r.fail(item, "a draw item is a map such as {vector: [1, 0, 0]}");
  // The kind is the first key that is not a common option.
  std::string kind;
  YAML::Node spec, kind_node;
  for (const auto& kv : item) {
    const std::string key = kv.first.Scalar();
    bool common = false;
    for (const char* k : kCommonKeys) common |= key == k;
    for (const char* k : kMarkKeys) common |= key == k;
    if (common || key == "at") continue;
    if (!kind.empty()) break;
    kind = key;
    kind_node.reset(kv.first);
    spec.reset(kv.second);
  }
  if (kind.empty() && item["label"]) {  // a free label: `label` is then the kind, not an option
    kind = "label";
    spec.reset(item["label"]);
  }
  if (kind.empty()) r.fail(item, "the item names no kind (vector, point, basis, …)");
  kind_out = kind;
  Common& c = c_out;
  c = read_common(r, item, s);
  auto keys = [&](const std::vector<const char*>& extra) {
    std::vector<const char*> all(kCommonKeys);
    all.push_back(kind.c_str());
    all.push_back("at");
    for (const char* e : extra) all.push_back(e);
    for (const auto& kv : item) {
      const std::string key = kv.first.Scalar();
      if (listed(key, all)) continue;
      if (std::find_if(kMarkKeys.begin(), kMarkKeys.end(), [&](const char* k) { return key == k; }) != kMarkKeys.end()) {
        refuse_mark_key(r, kv.first, kind);
      }
      if (label_option_beside_label(item, key)) refuse_label_option_beside(r, kv.first);
      r.fail_unknown_field(kv.first, kind, std::vector<std::string>(all.begin(), all.end()));
    }
  };
  const Vec3 at = item["at"] ? r.vector(item["at"]) : Vec3(Vec3::Zero());

  const ItemKind* k = find_item_kind(kind);
  if (!k) {
    if (label_option_beside_label(item, kind)) refuse_label_option_beside(r, kind_node);
    const std::string guess = closest(kind, item_kinds());
    r.fail(kind_node, "unknown item '" + kind + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
  }
  keys(k->keys);
  ItemContext x{r, item, spec, kind, c, s, panel, figure, at};
  k->build(x);
}

}  // namespace

}  // namespace geofig::scene
