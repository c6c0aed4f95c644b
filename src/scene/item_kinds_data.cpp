// Data: the trail of a point through an animation, and points read from a CSV file.
#include "scene/item_kind.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/limits.h"

namespace geofig::scene {

namespace {

using namespace item_marks;

// The path of a point through the frames so far, broken where it jumps
// (across the identified boundary of a rotation-space diagram, say).
void build_trail(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"point"}, "trail");
  if (!spec["point"]) r.fail(spec, "a trail needs the point it follows");
  const double jump = item["jump"] ? r.number(item["jump"]) : 1.0;
  const std::vector<Vec3> pts = r.trail ? r.trail(spec["point"]) : std::vector<Vec3>{};
  if (pts.empty()) {
    r.fail(item, "a trail follows a point through the frames of an animation, and this scene has no animate: "
                 "(a curve draws a path in a still figure)");
  }
  add_broken_path(pts, jump, c, s, panel);
  PointMark head;
  head.at = pts.back();
  head.color = c.color;
  head.radius_pt = c.radius_pt.value_or(2.4f);
  head.label = c.label;
  panel.points.push_back(head);
}

void build_csv_points(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"file"}, "csv_points");
  const std::filesystem::path file = std::filesystem::path(r.file()).parent_path() / r.word(spec["file"]);
  std::error_code size_error;
  if (std::filesystem::file_size(file, size_error) > base::kMaxCsvBytes && !size_error) {
    r.fail(spec["file"], file.string() + " is larger than the limit of " + std::to_string(base::kMaxCsvBytes >> 20) +
                             " MiB for a CSV file");
  }
  std::ifstream in(file);
  if (!in) r.fail(spec["file"], "cannot read " + file.string());
  figure.loaded_files.push_back(file.string());
  std::string header;
  std::getline(in, header);
  std::vector<std::string> cols;
  {
    std::stringstream hs(header);
    std::string col;
    while (std::getline(hs, col, ',')) cols.push_back(col);
  }
  auto index = [&](const char* name) {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == name) return int(i);
    }
    x.r.fail(x.spec["file"], std::string("the CSV file has no column ") + name);  // (lambdas cannot capture bindings in clang 14)
  };
  const int px = index("px"), py = index("py"), pz = index("pz");
  int cr = -1, cg = -1, cb = -1;
  if (std::find(cols.begin(), cols.end(), "r") != cols.end()) { cr = index("r"); cg = index("g"); cb = index("b"); }
  const int antipodes = item["antipodes"] ? r.whole(item["antipodes"], 0, int(base::kMaxCsvRows), "antipodes") : 0;
  const Color line_color = item["line_color"] ? r.color(item["line_color"]) : Color{0.33f, 0.33f, 0.33f, 1};
  std::string row;
  for (int k = 0; std::getline(in, row); ++k) {
    if (size_t(k) >= base::kMaxCsvRows) {
      r.fail(spec["file"], file.string() + " has more than the limit of " + std::to_string(base::kMaxCsvRows) + " rows");
    }
    std::vector<double> v;
    std::stringstream rs(row);
    std::string cell;
    while (std::getline(rs, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() < cols.size()) r.fail(spec["file"], file.string() + " row " + std::to_string(k + 2) + " is short");
    PointMark p;
    p.at = Vec3(v[size_t(px)], v[size_t(py)], v[size_t(pz)]);
    p.color = cr >= 0 ? Color{float(v[size_t(cr)]), float(v[size_t(cg)]), float(v[size_t(cb)]), 1} : c.color;
    p.radius_pt = c.radius_pt.value_or(1.2f);
    p.hidden = HiddenStyle::faded;
    panel.points.push_back(p);
    if (k < antipodes) {
      PointMark q = p;
      q.at = -p.at;
      panel.points.push_back(q);
      Common lc = c;
      lc.color = line_color;
      lc.width = c.width.value_or(0.25f);
      LineMark l = line({p.at, -p.at}, lc, s);
      l.label.reset();
      panel.lines.push_back(l);
    }
  }
}

}  // namespace

std::vector<ItemKind> data_kinds() {
  return {
      {"trail", {"jump", "label", "radius"}, build_trail},
      {"csv_points", {"antipodes", "line_color", "radius"}, build_csv_points},
  };
}

}  // namespace geofig::scene
