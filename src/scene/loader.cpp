#include "scene/loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <yaml-cpp/depthguard.h>

#include "base/limits.h"

#include "scene/items.h"
#include "scene/label_numbers.h"
#include "scene/loops.h"
#include "scene/objects.h"
#include "scene/plane_view.h"
#include "scene/step_range.h"
#include "scene/style.h"
#include "typeset/font.h"
#include "typeset/macros.h"

namespace geofig::scene {

namespace {

// A length on the page (scene/page_length.h): a number of pixels, or a
// number (an expression) with a unit, "12 cm", "30 mm", "4.5 in", "340 pt",
// "800 px"; with `names`, a named text width too (width: a4-article).
PageLength read_page_length(Reader& r, const YAML::Node& e, bool names) {
  const std::string w = e.IsScalar() ? e.Scalar() : "";
  if (names) {
    if (auto named = named_width(w)) return *named;
  }
  if (const auto suffix = unit_suffix(w)) {
    Position p = r.at(e);
    const Value len = evaluate(suffix->number, r.env(), p);
    if (!std::holds_alternative<double>(len)) r.fail(e, std::string("a length is a number of ") + kLengthUnitWords);
    const double v = std::get<double>(len);
    return suffix->unit.per_inch > 0 ? PageLength{v / suffix->unit.per_inch, true} : PageLength{v, false};
  }
  try {
    return PageLength{r.number(e), false};
  } catch (const SceneError& error) {
    // "5 furlongs": a value and a word that is no unit of length.
    const size_t space = w.find_last_of(' ');
    const std::string unit = space == std::string::npos ? "" : w.substr(space + 1);
    const auto letters = [](const std::string& s) {
      return std::all_of(s.begin(), s.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; });
    };
    // a5-article: a word of letters, digits and dashes where a page's name may stand
    const bool name_like = !w.empty() && std::isalpha(static_cast<unsigned char>(w[0])) &&
                           std::all_of(w.begin(), w.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-'; });
    if (names && name_like) r.fail(e, "unknown page width '" + w + "': a width is a length or one of " + named_width_words());
    if (unit.empty() || !letters(unit)) throw;
    try {
      (void)evaluate(w.substr(0, space), r.env(), r.at(e));  // a value before the word: the word stands for a unit
    } catch (const SceneError&) {
      throw error;
    }
    r.fail(e, "unknown unit '" + unit + "': a length is a number of pixels or a number with " + kLengthUnitWords);
  }
}

double length_in_pixels(Reader& r, const YAML::Node& e, double dpi) { return read_page_length(r, e, false).pixels_at(dpi); }

// alt: the words that stand for a figure or a panel where it cannot be seen.
std::string alt_text(Reader& r, const YAML::Node& n) {
  if (!n.IsScalar() || n.Scalar().find_first_not_of(" \t\n") == std::string::npos) {
    r.fail(n, "alt is a sentence saying what the figure shows, for a reader who cannot see it");
  }
  return n.Scalar();
}

// size: [W, H], or width: (a length or a named page width) with height: or
// without it, the height then from what the figure draws.
void read_figure_size(Reader& r, const YAML::Node& n, Figure& f) {
  const YAML::Node size = n["size"], width = n["width"], height = n["height"];
  if (size && (width || height)) r.fail(width ? width : height, "a figure has size: [W, H] or width: (with or without height:), not both");
  if (height && !width) r.fail(height, "height is given with width: the width of the figure comes first");
  if (!size && !width) return;
  if (size) {
    if (!size.IsSequence() || size.size() != 2) r.fail(size, "size is [width, height] in pixels, or [\"12 cm\", \"9 cm\"]");
    f.width = read_page_length(r, size[0], false);
    f.height = read_page_length(r, size[1], false);
  } else {
    f.width = read_page_length(r, width, true);
    f.height_from_content = !height || n["crop"];
    // Without a height, a canvas of the default 4:3 is cut to the rows the figure draws.
    f.height = height ? read_page_length(r, height, false) : PageLength{0.75 * f.width.value, f.width.physical};
  }
  const YAML::Node width_node = size ? size[0] : width, height_node = size ? size[1] : height ? height : width;
  if (auto why = side_in_pixels(f.width, f.dpi, f.width_px)) r.fail(width_node, *why);
  if (auto why = side_in_pixels(f.height, f.dpi, f.height_px)) r.fail(height_node, *why);
  if (auto why = image_area_problem(f.width_px, f.height_px)) r.fail(size ? size : width, *why);
}

// style: {macros: …}: \newcommand definitions, as one string (a YAML block
// of lines pasted from the document's preamble) or a list of them, each
// checked here at its place in the file; their text, one after another.
std::string read_macros(Reader& r, const YAML::Node& n) {
  std::vector<YAML::Node> parts;
  if (n.IsSequence()) {
    for (const auto& item : n) parts.push_back(item);
  } else {
    parts.push_back(n);
  }
  std::string all;
  for (const YAML::Node& part : parts) {
    if (!part.IsScalar()) r.fail(part, "macros are \\newcommand definitions: a string, or a list of them");
    const std::string text = part.Scalar();
    // Alone first, for its own mistakes at their column; then after those
    // before it, for a name defined twice.
    const auto check = [&](const std::string& definitions, bool alone) {
      auto defined = typeset::Macros::define(definitions);
      const auto* e = std::get_if<typeset::ParseError>(&defined);
      if (!e) return;
      Position p = r.at(part);
      std::string where;
      if (alone && text.find('\n') == std::string::npos) {
        p.column += e->column - 1 + (part.Tag() == "!" ? 1 : 0);  // a quoted string: its text starts after the quote
      } else if (alone) {  // a block of lines: which line
        const std::string before = text.substr(0, std::min(text.size(), size_t(e->column - 1)));
        where = "line " + std::to_string(1 + std::count(before.begin(), before.end(), '\n')) + " of the macros: ";
      }
      throw SceneError(p, where + e->message);
    };
    check(text, true);
    check(all + text, false);
    all += text + "\n";
  }
  return all;
}

// The tag of the panel at `index`: (a) … (z), then (aa), (ab), ….
std::string panel_tag(size_t index) {
  std::string letters(1, char('a' + index % 26));
  if (index >= 26) letters.insert(letters.begin(), char('a' + index / 26 - 1));
  return "(" + letters + ")";
}

// style: {font: …}: a name of typeset::font_names() or a font file's path,
// relative to the scene; refused here, at its place, when unknown, missing,
// or a font with no MATH table.
typeset::FontFaces read_font(Reader& r, const YAML::Node& n) {
  auto chosen = typeset::choose_font(r.word(n), std::filesystem::path(r.file()).parent_path());
  if (auto* e = std::get_if<std::string>(&chosen)) r.fail(n, *e);
  auto faces = std::get<typeset::FontFaces>(std::move(chosen));
  try {
    typeset::load_fonts(faces);
  } catch (const std::runtime_error& e) {
    r.fail(n, e.what());
  }
  return faces;
}

// background: "transparent" (PNG alpha 0), or a colour, with alpha for a tinted see-through paper.
Color read_background(const Reader& r, const YAML::Node& bg) {
  if (bg.IsScalar() && bg.Scalar() == "transparent") return Color{1, 1, 1, 0};
  return r.color(bg);
}

// The keys a style sets, in a scene's style: map and in a style file alike.
// A style file's `palette` comes first, so its colours name the others'.
void read_style_keys(Reader& r, const YAML::Node& st, Figure& f) {
  if (const YAML::Node palette = st["palette"]) {
    if (!palette.IsMap()) r.fail(palette, "palette is a map of colour names to colours: {navy: '#1d3557'}");
    for (const auto& kv : palette) {
      const std::string name = r.word(kv.first);
      const Color c = r.color(kv.second);
      auto& colours = f.style.palette;
      const auto same = std::find_if(colours.begin(), colours.end(), [&](const auto& e) { return e.first == name; });
      if (same != colours.end()) same->second = c;
      else colours.emplace_back(name, c);
    }
  }
  if (st["macros"]) f.style.macros = read_macros(r, st["macros"]);
  if (st["font"]) f.style.font = read_font(r, st["font"]);
  if (const YAML::Node theme = st["theme"]) {
    const std::string w = r.word(theme);
    std::vector<std::string> words;
    for (const auto& [name, t] : theme_names()) words.push_back(name);
    const auto it = std::find_if(theme_names().begin(), theme_names().end(), [&](const auto& e) { return e.first == w; });
    if (it == theme_names().end()) {
      const std::string near = closest(w, words);
      r.fail(theme, "unknown theme '" + w + "' (lecture, dark, print or colorblind)" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    f.style.theme = it->second;
  }
  if (st["background"]) f.background = read_background(r, st["background"]);
  if (st["label"]) f.style.label_pt = r.number(st["label"]);
  if (st["halo"]) f.style.halo_pt = r.number(st["halo"]);
  if (st["stroke"]) f.style.stroke_pt = r.number(st["stroke"]);
  if (st["arrow"]) f.style.arrow_pt = r.number(st["arrow"]);
  if (st["head_length"]) f.style.head_length_pt = r.number(st["head_length"]);
  if (st["head_width"]) f.style.head_width_pt = r.number(st["head_width"]);
  if (st["hidden"]) f.style.hidden = r.hidden(st["hidden"]);
}

#define GEOFIG_STYLE_KEYS \
  "label", "halo", "stroke", "arrow", "head_length", "head_width", "hidden", "macros", "font", "theme", "palette", \
      "background"

// style: FILE (or style: {file: FILE, …}): a course's style, a YAML map of
// the keys a style: map takes, found relative to the scene. Its mistakes are
// reported at their place in it; it is one of the files the figure is made
// from (depfiles, watch, the resume key of animations).
void read_style_file(Reader& r, const YAML::Node& name, Figure& f) {
  const std::filesystem::path path = std::filesystem::path(r.file()).parent_path() / r.word(name);
  if (!std::filesystem::is_regular_file(path)) r.fail(name, "style file " + path.string() + " not found");
  const SceneDocument style = parse_scene(path.string());
  Environment env;  // a style sees none of the scene's names: it serves every figure of a course
  Reader in_file(path.string(), env);
  if (!style.doc.IsMap()) throw SceneError(Position{path.string(), 1, 1}, "a style file is a map of style keys (label, font, palette, macros …)");
  in_file.check_keys(style.doc, {GEOFIG_STYLE_KEYS}, "the style file");
  in_file.palette = &f.style.palette;
  read_style_keys(in_file, style.doc, f);
  f.loaded_files.push_back(path.string());
}

// style: lecture (the default), style: FILE, or a map of keys over the
// lecture style, with file: FILE for a style file the map's keys override.
void read_style(Reader& r, const YAML::Node& st, Figure& f) {
  r.palette = &f.style.palette;
  if (st.IsScalar()) {
    const std::string w = r.word(st);
    const std::string ext = std::filesystem::path(w).extension().string();
    if (ext == ".yaml" || ext == ".yml") read_style_file(r, st, f);
    else if (w != "lecture") r.fail(st, "style is lecture, a style file (course.yaml), or a map of values over the lecture style");
    return;
  }
  r.check_keys(st, {"file", GEOFIG_STYLE_KEYS}, "style");
  if (st["file"]) read_style_file(r, st["file"], f);
  read_style_keys(r, st, f);
}

#undef GEOFIG_STYLE_KEYS

void read_figure(Reader& r, const YAML::Node& n, Figure& f) {
  r.check_keys(n, {"alt", "steps", "size", "width", "height", "dpi", "style", "columns", "background", "crop", "margin", "formats", "surfaces", "tags"}, "figure");
  if (const YAML::Node surfaces = n["surfaces"]) {
    const std::string w = r.word(surfaces);
    if (w == "auto") f.vector_surfaces = VectorSurfaces::automatic;
    else if (w == "image") f.vector_surfaces = VectorSurfaces::images;
    else if (w == "vector") f.vector_surfaces = VectorSurfaces::fills;
    else r.fail(surfaces, "surfaces is auto, image or vector: how a PDF or SVG draws its flat surfaces");
  }
  if (const YAML::Node formats = n["formats"]) {
    // formats: pdf, or formats: [pdf, png]: each file the figure is written as
    if (!formats.IsScalar() && !(formats.IsSequence() && formats.size() > 0)) {
      r.fail(formats, std::string("formats is a format or a list of them (") + kFormatWords + ")");
    }
    const auto add = [&](const YAML::Node& e) {
      const auto format = format_named(r.word(e));
      if (!format) r.fail(e, "unknown format '" + e.Scalar() + "' (" + kFormatWords + ")");
      if (std::find(f.formats.begin(), f.formats.end(), *format) != f.formats.end()) r.fail(e, "format " + e.Scalar() + " is listed twice");
      f.formats.push_back(*format);
    };
    if (formats.IsScalar()) add(formats);
    else for (const YAML::Node& e : formats) add(e);
  }
  if (const YAML::Node tags = n["tags"]) {
    const std::string w = r.word(tags);
    if (w != "on" && w != "off") r.fail(tags, "tags is on (the panels of a figure tagged (a), (b), …) or off");
    f.tags = w == "on";
  }
  if (n["columns"]) {
    f.columns = r.whole(n["columns"], 1, base::kMaxPanels, "columns (panels per row)");
  }
  if (n["dpi"]) {
    f.dpi = r.number(n["dpi"]);
    if (!(f.dpi >= base::kMinDpi && f.dpi <= base::kMaxDpi)) r.fail(n["dpi"], "dpi must be between 10 and 4800");
  }
  read_figure_size(r, n, f);
  if (n["alt"]) f.alt = alt_text(r, n["alt"]);
  const YAML::Node crop = n["crop"];
  if (crop && r.word(crop) != "content") r.fail(crop, "crop is 'content': the canvas cut to what the figure draws");
  f.crop_asked = bool(crop);
  if (crop || f.height_from_content) {
    f.crop_margin_px = n["margin"] ? length_in_pixels(r, n["margin"], f.dpi) : 2.0 / 25.4 * f.dpi;
    if (!(*f.crop_margin_px >= 0 && *f.crop_margin_px <= base::kMaxImageSide)) r.fail(n["margin"], "the margin is a length from 0 to the image's size");
  } else if (n["margin"]) {
    r.fail(n["margin"], "margin is the space kept around the content when the figure has crop: content, or a width and no height");
  }
  if (const YAML::Node st = n["style"]) read_style(r, st, f);
  if (const YAML::Node bg = n["background"]) f.background = read_background(r, bg);  // over the style's
}

CameraSpec read_camera(Reader& r, const YAML::Node& n, double dpi, bool animated) {
  r.check_keys(n, {"eye", "target", "up", "fov", "elevation", "azimuth", "distance", "projection", "height", "fit", "margin"},
               "camera");
  CameraSpec c;
  if (const YAML::Node fit = n["fit"]) {
    if (fit.IsMap()) {
      // fit: {content, share: row}: YAML reads a bare key as one with no value.
      r.check_keys(fit, {"content", "share"}, "fit");
      if (!fit["content"] || !fit["content"].IsNull()) {
        r.fail(fit, "fit is 'content', or {content, share: row} (or figure): the views of panels compared at one scale");
      }
      if (const YAML::Node share = fit["share"]) {
        const std::string w = r.word(share);
        if (w == "row") c.fit_share = FitShare::row;
        else if (w == "figure") c.fit_share = FitShare::figure;
        else if (w != "none") r.fail(share, "share is row (the panels of its row at one scale), figure (all of the figure's) or none");
      }
    } else if (r.word(fit) != "content") {
      r.fail(fit, "fit is 'content' (the view fitted to what the panel draws), or {content, share: row} (or figure)");
    }
    if (animated) r.fail(fit, "fit: content would move the camera from frame to frame of the animation; give the view by hand");
    // What fit chooses cannot be given too: the old value would be silently overridden.
    for (const char* key : {"distance", "height"}) {
      if (n[key]) r.fail(n[key], std::string("fit: content chooses the camera's ") + key + "; leave it out");
    }
    c.fit_margin_px = n["margin"] ? length_in_pixels(r, n["margin"], dpi) : default_fit_margin_px(dpi);
    if (!(*c.fit_margin_px >= 0 && *c.fit_margin_px <= base::kMaxImageSide)) {
      r.fail(n["margin"], "the margin is a length from 0 to the image's size");
    }
  } else if (n["margin"]) {
    r.fail(n["margin"], "margin is the space kept free at the panel's edges when the camera has fit: content");
  }
  if (n["projection"]) {
    const std::string p = r.word(n["projection"]);
    if (p == "orthographic") {
      c.projection = ProjectionKind::orthographic;
      c.eye = Vec3(0, 0, 10);
      c.up = Vec3(0, 1, 0);
    } else if (p != "perspective") {
      r.fail(n["projection"], "projection is perspective or orthographic");
    }
  }
  if (n["target"]) c.target = r.vector(n["target"]);
  if (c.projection == ProjectionKind::orthographic && !n["eye"]) c.eye = c.target + Vec3(0, 0, 10);
  if (n["elevation"] || n["azimuth"] || n["distance"]) {
    // The workloads' convention (docs/workloads.md): the eye at T + d (cos e cos a, cos e sin a, sin e), degrees.
    const double e = (n["elevation"] ? r.number(n["elevation"]) : 20) * std::numbers::pi / 180;
    const double a = (n["azimuth"] ? r.number(n["azimuth"]) : -50) * std::numbers::pi / 180;
    const double d = n["distance"] ? r.number(n["distance"]) : 7;
    c.eye = c.target + d * Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  }
  if (n["eye"]) c.eye = r.vector(n["eye"]);
  if (n["up"]) c.up = r.vector(n["up"]);
  if (n["fov"]) c.fov_deg = r.number(n["fov"]);
  if (n["height"]) c.height = r.number(n["height"]);
  if ((c.eye - c.target).norm() < 1e-9) r.fail(n, "the camera's eye is at its target");
  if ((c.eye - c.target).cross(c.up).norm() < 1e-9) r.fail(n, "the camera's up is along its view direction");
  if (!(c.fov_deg > 1 && c.fov_deg < 170)) r.fail(n["fov"], "fov is between 1 and 170 degrees");
  return c;
}

size_t marks_of(const PanelSpec& p) {
  return p.arrows.size() + p.points.size() + p.lines.size() + p.surfaces.size() + p.meshes.size() + p.texts.size();
}

// The items of a draw list, loops (scene/loops.h) unrolled as they are read.
void add_items(Reader& r, const YAML::Node& list, const StyleSpec& style, PanelSpec& panel, Figure& f, size_t earlier,
               int loop_depth) {
  for (const auto& item : list) {
    if (is_loop(item)) {
      for_each_iteration(r, item, loop_depth, "draw", [&](const YAML::Node& body) {
        add_items(r, body, style, panel, f, earlier, loop_depth + 1);
      });
      continue;
    }
    add_item(r, item, style, panel, f);
    if (earlier + marks_of(panel) > base::kMaxMarks) {
      r.fail(item, "the figure has more than the limit of " + std::to_string(base::kMaxMarks) +
                       " marks (points, lines, arrows, surfaces, meshes, texts)");
    }
  }
}

void read_draw(Reader& r, const YAML::Node& list, const StyleSpec& style, PanelSpec& panel, Figure& f) {
  if (!list.IsSequence()) r.fail(list, "draw is a list of items");
  if (list.size() == 0) r.fail(list, "draw is empty: the figure would show nothing");
  size_t earlier = 0;  // the marks of the panels before this one
  for (const auto& p : f.panels) earlier += marks_of(p);
  add_items(r, list, style, panel, f, earlier, 0);
}

// The definitions of `let`: a map of names to objects, or a list of such maps
// and loops whose names may carry the loop's values ('P{= k}').
void define_objects(Reader& r, const YAML::Node& let, std::vector<std::pair<std::string, Record>>* objects, int depth) {
  Environment& env = r.env();
  auto define = [&](const YAML::Node& map) {
    for (const auto& kv : map) {
      const std::string& key = kv.first.Scalar();
      if (key.find('(') != std::string::npos && key.find("{=") == std::string::npos) {  // f(t): EXPR, not 'P{= round(k)}'
        define_function(r, kv.first, kv.second);
        continue;
      }
      const std::string name = with_numbers(kv.first.Scalar(), env, r.at(kv.first));
      define_object(r, name, kv.second);
      if (!objects) continue;
      if (auto it = env.objects.find(name); it != env.objects.end()) {
        objects->emplace_back(name, it->second);
      } else if (auto p = env.params.find(name); p != env.params.end()) {
        // A number the scene computes (`d: 'det(A)'`): listed with the objects, so inspect shows it.
        Record number;
        number.kind = "number";
        number.main = "value";
        number.set("value", p->second);
        objects->emplace_back(name, number);
      }
    }
  };
  if (let.IsMap()) return define(let);
  for (const auto& entry : let) {
    if (!entry.IsMap()) r.fail(entry, "an entry of let is a map of names to objects, or a loop");
    if (entry["for"]) {
      for_each_iteration(r, entry, depth, "let", [&](const YAML::Node& body) { define_objects(r, body, objects, depth + 1); });
    } else {
      define(entry);
    }
  }
}

// Parameters and named objects: the part of a scene a frame changes.
void define_environment(Reader& r, const YAML::Node& doc, const std::map<std::string, double>& overrides,
                        std::vector<std::pair<std::string, Record>>* objects) {
  Environment& env = r.env();
  if (const YAML::Node p = doc["params"]) {
    if (!p.IsMap()) r.fail(p, "params is a map of names to numbers");
    for (const auto& kv : p) env.params[kv.first.Scalar()] = r.number(kv.second);
  }
  for (const auto& [k, v] : overrides) env.params[k] = v;
  if (const YAML::Node let = doc["let"]) {
    if (!let.IsMap() && !let.IsSequence()) r.fail(let, "let is a map of names to objects, or a list of such maps and loops");
    define_objects(r, let, objects, 0);
  }
}

// A --param must name a parameter the scene has (under params: or animated):
// a misspelt name would otherwise be ignored and the figure silently wrong.
void check_overrides(const SceneDocument& scene, const std::map<std::string, double>& overrides) {
  std::vector<std::string> names;
  if (const YAML::Node p = scene.doc["params"]; p && p.IsMap()) {
    for (const auto& kv : p) names.push_back(kv.first.Scalar());
  }
  if (scene.animation) {
    for (const auto& s : scene.animation->segments) for (const auto& kv : s.params) names.push_back(kv.first);
  }
  for (const auto& kv : overrides) {
    if (std::find(names.begin(), names.end(), kv.first) != names.end()) continue;
    std::string message = "--param " + base::quoted(kv.first) + ": the scene has no parameter of that name";
    if (const std::string near = closest(kv.first, names); !near.empty()) message += "; did you mean '" + near + "'?";
    else if (names.empty()) message += " (it has no params)";
    throw SceneError(Position{scene.path, 0, 0}, message);
  }
}

Figure load(const SceneDocument& scene, const std::map<std::string, double>& overrides, int frame, int step,
            bool draw_required) {
  const YAML::Node& doc = scene.doc;
  const std::string& path = scene.path;
  Environment env;
  Reader r(path, env);
  Figure f;
  f.file = path;
  f.style = lecture_style().sizes;  // every figure starts from the lecture style
  if (!doc.IsMap()) throw SceneError(Position{path, 1, 1}, "a scene is a map with figure, camera, let and draw");
  r.check_keys(doc, {"figure", "camera", "params", "let", "draw", "panels", "animate"}, "the scene");
  if (doc["figure"]) read_figure(r, doc["figure"], f);
  if (f.height_from_content && doc["animate"]) {
    r.fail(doc["figure"]["width"], "the figure takes its height from what it draws (a width with no height, or with crop: content), which would change from frame to frame; give width and height");
  }
  // The style's macros, for the labels read from here on (checked by read_figure).
  const auto macros = typeset::Macros::define(f.style.macros);
  r.macros = std::get_if<typeset::Macros>(&macros);
  std::map<std::string, double> params = scene.animation ? scene.animation->params_at(frame) : std::map<std::string, double>{};
  check_overrides(scene, overrides);
  for (const auto& [k, v] : overrides) params[k] = v;
  if (scene.steps > 0) {
    // The step of a build is a variable of every expression: `opacity: "step < 3 ? 1 : 0.3"`.
    if (const YAML::Node p = doc["params"]; p && p.IsMap() && p["step"]) {
      r.fail(p["step"], "step is the number of the build's step (figure: {steps: N}); name the parameter otherwise");
    }
    f.steps = scene.steps;
    f.step = step > 0 ? step : scene.steps;
    params["step"] = f.step;
  }
  define_environment(r, doc, params, &f.objects);
  // Trails evaluate a point at every frame so far, each in its own
  // environment; the frames evaluated before are remembered (TrailCache), so
  // an animation costs each frame's evaluation once.
  r.trail = [&scene, &overrides, frame](const YAML::Node& point) {
    if (!scene.animation) return std::vector<Vec3>{};
    TrailCache& cache = *scene.trails;
    if (cache.overrides != overrides) cache = TrailCache{overrides, {}};
    std::vector<Vec3>& pts = cache.points[point.Mark().pos];
    const std::map<std::string, double> animated = scene.animation->params_at(0);
    for (int j = int(pts.size()); j <= frame; ++j) {
      Environment ej;
      Reader rj(scene.path, ej);
      std::map<std::string, double> pj = scene.animation->params_at(j);
      for (const auto& [k, v] : overrides) {
        if (!animated.count(k)) pj[k] = v;  // fixed overrides, not the animated ones
      }
      define_environment(rj, scene.doc, pj, nullptr);
      pts.push_back(rj.vector(point));
    }
    return std::vector<Vec3>(pts.begin(), pts.begin() + frame + 1);
  };
  const bool animated = bool(doc["animate"]);
  const CameraSpec camera = doc["camera"] ? read_camera(r, doc["camera"], f.dpi, animated) : space_default_camera();
  if (doc["panels"]) {
    if (doc["draw"]) r.fail(doc["draw"], "a scene has either draw (one panel) or panels, not both");
    const YAML::Node panels = doc["panels"];
    if (!panels.IsSequence() || panels.size() == 0) r.fail(panels, "panels is a list of {camera, draw}");
    if (panels.size() > size_t(base::kMaxPanels)) {
      r.fail(panels, "a figure has at most " + std::to_string(base::kMaxPanels) + " panels");
    }
    for (const auto& p : panels) {
      r.check_keys(p, {"alt", "camera", "draw", "tag", "width"}, "a panel");
      const size_t index = f.panels.size();
      PanelSpec spec;
      if (p["width"]) {
        spec.width = r.number(p["width"]);
        if (!(spec.width >= 0.01 && spec.width <= 100)) {
          r.fail(p["width"], "a panel's width is its share of its row, relative to the others' (1 each by default), from 0.01 to 100");
        }
      }
      spec.camera = p["camera"] ? read_camera(r, p["camera"], f.dpi, animated) : camera;
      // Tagged (a), (b), … in order, as the notes' figures are, unless a tag
      // is written (`tag: ''` for none) or the figure's tags are off; one panel alone has none.
      if (p["tag"]) spec.tag = r.word(p["tag"]);
      else if (f.tags && panels.size() > 1) spec.tag = panel_tag(index);
      if (p["alt"]) spec.alt = alt_text(r, p["alt"]);
      if (!p["draw"]) r.fail(p, "the panel has no draw: the items it shows");
      read_draw(r, p["draw"], f.style, spec, f);
      f.panels.push_back(std::move(spec));
    }
  } else if (doc["draw"] || draw_required) {
    PanelSpec spec;
    spec.camera = camera;
    if (!doc["draw"]) throw SceneError(Position{path, 1, 1}, "the scene has no draw: the items the figure shows");
    read_draw(r, doc["draw"], f.style, spec, f);
    f.panels.push_back(std::move(spec));
  }
  choose_default_views(f, animated);
  return f;
}

Animation read_animation(Reader& r, const YAML::Node& n) {
  r.check_keys(n, {"frames", "fps", "loop", "params", "segments"}, "animate");
  Animation a;
  if (n["fps"]) a.fps = r.number(n["fps"]);
  if (!(a.fps > 0 && a.fps <= 240)) r.fail(n["fps"], "fps is between 0 and 240");
  if (n["loop"]) a.loop = r.boolean(n["loop"]);
  auto read_params = [&](const YAML::Node& p, Segment& s) {
    if (!p.IsMap()) r.fail(p, "params is a map of names to {from, to, easing}");
    for (const auto& kv : p) {
      r.check_keys(kv.second, {"from", "to", "easing"}, "an animated parameter");
      Ramp ramp;
      ramp.from = kv.second["from"] ? r.number(kv.second["from"]) : 0.0;
      ramp.to = kv.second["to"] ? r.number(kv.second["to"]) : ramp.from;
      if (const YAML::Node e = kv.second["easing"]) {
        const std::string w = r.word(e);
        if (w == "linear") ramp.easing = Easing::linear;
        else if (w == "in_out") ramp.easing = Easing::in_out;
        else if (w == "in") ramp.easing = Easing::in;
        else if (w == "out") ramp.easing = Easing::out;
        else r.fail(e, "easing is linear, in, out or in_out");
      }
      s.params[kv.first.Scalar()] = ramp;
    }
  };
  // The total is a double, so no sum of segments overflows an int.
  double total = 0;
  const std::string most = std::to_string(base::kMaxFrames);
  auto frames_of = [&](const YAML::Node& f) {
    const int v = r.whole(f, 1, int(base::kMaxFrames), "frames");
    total += v;
    if (total > double(base::kMaxFrames)) r.fail(f, "an animation has at most " + most + " frames in all its segments");
    return int(v);
  };
  if (n["segments"]) {
    if (n["params"] || n["frames"]) r.fail(n, "animate has either frames and params, or segments");
    if (!n["segments"].IsSequence() || n["segments"].size() == 0) r.fail(n["segments"], "segments is a list of {frames, params}");
    if (n["segments"].size() > base::kMaxSegments) {
      r.fail(n["segments"], "an animation has at most " + std::to_string(base::kMaxSegments) + " segments");
    }
    for (const auto& seg : n["segments"]) {
      r.check_keys(seg, {"frames", "params", "hold"}, "a segment");
      if (!seg["frames"]) r.fail(seg, "a segment needs its number of frames");
      Segment s;
      s.frames = frames_of(seg["frames"]);
      if (seg["params"]) read_params(seg["params"], s);
      a.segments.push_back(s);
    }
  } else {
    if (!n["frames"]) r.fail(n, "animate needs its number of frames");
    Segment s;
    s.frames = frames_of(n["frames"]);
    if (n["params"]) read_params(n["params"], s);
    a.segments.push_back(s);
  }
  return a;
}


// yaml-cpp's message for a scene it cannot parse, with what is wrong where
// the usual causes are known: a tab in the indentation (YAML indents with
// spaces only; yaml-cpp says "illegal map value" a line later, or "illegal
// tab") and an entry indented out of line with its neighbours ("end of map
// not found").
SceneError yaml_error(const std::string& text, const std::string& path, const YAML::Exception& e) {
  const int error_line = e.mark.line + 1;
  int line = 1;
  for (size_t start = 0; start < text.size() && line <= error_line; ++line) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const size_t indent_end = std::min(text.find_first_not_of(" \t", start), end);
    for (size_t tab = start; tab < indent_end; ++tab) {
      if (text[tab] == '\t') {
        return SceneError(Position{path, line, int(tab - start) + 1}, "a tab in the indentation: YAML indents with spaces only");
      }
    }
    start = end + 1;
  }
  const Position at{path, error_line, e.mark.column + 1};
  for (const char* misaligned : {"end of map not found", "end of sequence not found", "illegal block entry"}) {
    if (e.msg == misaligned) {
      return SceneError(at, "not valid YAML (" + e.msg + "): line " + std::to_string(error_line) +
                                " is indented out of line with the entries above it; the entries of one map or list "
                                "start at the same column");
    }
  }
  return SceneError(at, "not valid YAML: " + e.msg);
}

}  // namespace


SceneDocument parse_scene_text(const std::string& text, const std::string& path) {
  if (text.size() > base::kMaxSceneBytes) {
    throw SceneError(Position{path, 0, 0}, "the scene is larger than the limit of " +
                                               std::to_string(base::kMaxSceneBytes >> 20) + " MiB");
  }
  SceneDocument s;
  s.path = path;
  s.digest = base::digest_of(text);
  try {
    s.doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own guard; its message says only "bad file"
    throw SceneError(Position{path, e.mark.line + 1, e.mark.column + 1},
                     "not valid YAML: nested deeper than yaml-cpp's limit of " + std::to_string(e.depth() - 1) + " levels");
  } catch (const YAML::Exception& e) {
    throw yaml_error(text, path, e);
  }
  if (s.doc.IsMap() && s.doc["animate"]) {
    Environment env;
    Reader r(path, env);
    s.animation = read_animation(r, s.doc["animate"]);
  }
  // The steps are known before any step is evaluated: a command renders each.
  if (s.doc.IsMap() && s.doc["figure"].IsMap() && s.doc["figure"]["steps"]) {
    Environment env;
    Reader r(path, env);
    const YAML::Node n = s.doc["figure"]["steps"];
    s.steps = r.whole(n, 1, kMaxSteps, "steps (the pages of a build)");
    if (s.animation) {
      r.fail(n, "a figure with steps is a build of pages, not an animation: give it either steps or animate");
    }
  }
  return s;
}

SceneDocument parse_scene(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > base::kMaxSceneBytes) {
    throw SceneError(Position{path, 0, 0}, "the scene file is larger than the limit of " +
                                               std::to_string(base::kMaxSceneBytes >> 20) + " MiB");
  }
  std::ifstream in(path);
  if (!in) throw SceneError(Position{path, 0, 0}, "cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene_text(ss.str(), path);
}

Figure evaluate_scene(const SceneDocument& scene, const std::map<std::string, double>& params, int frame, int step) {
  return load(scene, params, frame, step, true);
}

Figure evaluate_scene_objects(const SceneDocument& scene) { return load(scene, {}, 0, 0, false); }

Figure load_scene_text(const std::string& text, const std::string& path, const std::map<std::string, double>& params) {
  return evaluate_scene(parse_scene_text(text, path), params);
}

Figure load_scene(const std::string& path, const std::map<std::string, double>& params) {
  return evaluate_scene(parse_scene(path), params);
}

}  // namespace geofig::scene
