// An evaluated scene: what the figure shows, as marks with every number
// computed (by the geometry core where the notes define the construction).
// The figure module turns this into a DrawList (figure/figure_drawlist.h);
// it knows no YAML.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/circle_arc.h"
#include "scene/diagnostic.h"
#include "scene/output_format.h"
#include "scene/page_length.h"
#include "scene/value.h"
#include "typeset/font_choice.h"

namespace geofig::scene {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

enum class HiddenStyle { hide, dashed, faded, on_top };
// `automatic`: beyond the end of the arrow (or above-right of a point), chosen on screen.
enum class Placement { automatic, center, above, below, left, right, above_left, above_right, below_left, below_right };

struct LabelSpec {
  std::string text;  // TeX, set by the typesetter
  Placement placement = Placement::automatic;
  Position at;       // where the label's string stands in the file, for its errors
  std::optional<double> size_pt;  // `size:` of this label; unset: the style's label size
};

struct ArrowMark {
  Vec3 from = Vec3::Zero(), to = Vec3::UnitX();
  Color color;
  bool cone = false;          // shaded 3D head instead of flat line art
  float width_pt = 1.0f;
  std::vector<float> dash;    // flat only: a dashed (construction) shaft
  HiddenStyle hidden = HiddenStyle::dashed;
  bool hidden_behind_translucent = false;  // `hidden_behind: all`
  std::optional<LabelSpec> label;
  // Where the label stands (`label_at`); unset: at the tip, beyond it on screen.
  std::optional<Vec3> label_anchor;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

struct PointMark {
  Vec3 at = Vec3::Zero();
  Color color;
  float radius_pt = 2.2f;
  bool hollow = false;
  HiddenStyle hidden = HiddenStyle::faded;
  bool hidden_behind_translucent = false;  // `hidden_behind: all`
  std::optional<LabelSpec> label;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

// A circular arc kept analytic: the back end samples it for its view.
struct ArcPath {
  geometry::CircleArc arc;
  int segments = 0;  // samples along the arc; 0: as many as its size on screen needs
};

struct LineMark {
  std::vector<Vec3> points;         // empty when `arc` is set
  std::optional<ArcPath> arc;       // the line is this arc
  bool head = false;                // an arrowhead at its end, along the line
  std::vector<double> heads;        // arrowheads inside it, tips at these fractions of its length
  bool closed = false;
  Color color;
  float width_pt = 0.8f;
  std::vector<float> dash;  // points; empty = solid
  HiddenStyle hidden = HiddenStyle::dashed;
  bool hidden_behind_translucent = false;  // `hidden_behind: all`
  std::optional<LabelSpec> label;
  // Where the label stands (`label_at`); unset: the line's middle point.
  std::optional<Vec3> label_anchor;
  // Drawn hidden or seen as a whole, never switching style inside (a
  // right-angle square, draw/whole_mark.h).
  bool whole = false;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

// The surfaces draw knows (draw::SurfaceShape), by the same names.
enum class Shape { parallelogram, sphere, hemisphere, disc, cylinder_band, cone };

struct SurfaceMark {
  Shape shape = Shape::parallelogram;
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY();  // parallelogram: corner and sides
  Vec3 center = Vec3::Zero(), axis = Vec3::UnitZ();  // centre; disc normal, band or cone axis, hemisphere side
  double radius = 1, z0 = 0, z1 = 1;
  Color color;
  bool lit = true, outline = false;
  HiddenStyle outline_hidden = HiddenStyle::hide;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

struct MeshMark {
  std::string file;            // resolved path
  Position at;
  Mat3 R = Mat3::Identity();   // world_T_body: x_world = R (scale x) + t
  Vec3 t = Vec3::Zero();
  double scale = 1;
  Color color;
  bool outline = true;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

struct TextMark {
  Vec3 at = Vec3::Zero();
  LabelSpec label;
  Color color;
  std::string source;  // the item that made it, "vector at file:line:col", for reports
  std::string name;    // what the scene calls it ("beta_star.b2"), when it draws a named object
};

enum class ProjectionKind { perspective, orthographic };

// Which fitted panels take one scale (camera: {fit: {content, share: …}}):
// each its own, those of its row, or those of the whole figure that ask for it.
enum class FitShare { none, row, figure };

// Where a panel's camera comes from: written in the scene, or the default a
// panel without one takes (scene/plane_view.h): the view of space, or the
// plane's when everything the panel draws lies in z = 0.
enum class CameraChoice { written, space_default, plane_default };

// The margin fit: content keeps free at a panel's edges unless told (2 mm), in pixels at `dpi`.
inline double default_fit_margin_px(double dpi) { return 2.0 / 25.4 * dpi; }

struct CameraSpec {
  CameraChoice choice = CameraChoice::written;
  ProjectionKind projection = ProjectionKind::perspective;
  Vec3 eye{4.5, -6, 3.2}, target{0, 0, 0}, up{0, 0, 1};
  double fov_deg = 28;
  double height = 4;  // orthographic view height
  // Set: the camera is fitted to what its panel draws (camera: {fit: content}),
  // keeping this much free at the panel's edges; eye and target then give only the direction.
  std::optional<double> fit_margin_px;
  FitShare fit_share = FitShare::none;
};

struct PanelSpec {
  CameraSpec camera;
  std::string tag;  // "(a)"…, text set upright; empty: none
  std::string alt;  // what the panel shows, in words (a screen reader's); empty: none
  double width = 1;  // its share of its row, relative to the other panels' (draw::panel_grid)
  std::vector<ArrowMark> arrows;
  std::vector<PointMark> points;
  std::vector<LineMark> lines;
  std::vector<SurfaceMark> surfaces;
  std::vector<MeshMark> meshes;
  std::vector<TextMark> texts;
};

// A theme recolours a whole figure for where it is shown (figure/theme.h):
// the lecture palette on white; dark slides; grey print; a palette that
// colour-blind readers tell apart, with letters where colour alone told.
enum class Theme { lecture, dark, print, colorblind };

struct StyleSpec {
  double label_pt = 11;      // the em of labels
  double halo_pt = 1.6;
  double stroke_pt = 0.8;
  double arrow_pt = 1.1;     // shaft width of flat arrows
  double head_length_pt = 7.5, head_width_pt = 4.8;
  // The course's \newcommand definitions (style: {macros: …}), one after
  // another; checked when the scene is read, expanded in every label.
  std::string macros;
  // The faces labels are set in (style: {font: pagella}); none: Latin Modern.
  std::optional<typeset::FontFaces> font;
  // Colours a style names (style: {palette: {navy: '#1d3557'}}), found
  // before the lecture palette's: added, or in place of one of its names.
  std::vector<std::pair<std::string, Color>> palette;
  Theme theme = Theme::lecture;  // style: {theme: dark}
  // The hidden style of every item that gives none of its own (style:
  // {hidden: faded}), as if each wrote it; none: each kind's own default.
  std::optional<HiddenStyle> hidden;
};

struct Figure {
  std::string file;                 // the scene file
  int width_px = 1600, height_px = 1200;
  double dpi = 300;
  // The size as given (size:, width:, height:; --size, --width), of which
  // width_px and height_px are the pixels at the dpi (set_pixel_size): a
  // length with a unit keeps its size on the page when --dpi changes the dpi.
  PageLength width{1600}, height{1200};
  // width: without height (or with crop: content): the canvas, `height` high,
  // is cut to the rows the figure draws, keeping its whole width, so the
  // figure is as wide as asked and as high as its content.
  bool height_from_content = false;
  int columns = 0;                  // panels per row; 0: all in one row
  bool tags = true;                 // figure: {tags: off}: panels without a tag of their own get none
  Color background{1, 1, 1, 1};     // the paper; alpha 0: transparent
  std::string alt;                  // figure: {alt: …}, what the figure shows in words; empty: none
  std::optional<double> crop_margin_px;  // set: the canvas is cut to the content, with this margin
  bool crop_asked = false;          // crop: content in the scene, not only a width without a height
  // figure: {steps: N}: a build of N pages, each the scene evaluated at its
  // step (items' show:/hide:, the expression variable `step`); 0: none.
  int steps = 0;
  int step = 0;  // the step this figure is (1..steps); 0 without steps
  std::vector<OutputFormat> formats;     // figure: {formats: [pdf, png]}; empty: as the command says (PNG)
  VectorSurfaces vector_surfaces = VectorSurfaces::automatic;  // figure: {surfaces: ...}
  StyleSpec style;
  std::vector<PanelSpec> panels;
  std::vector<std::pair<std::string, Record>> objects;  // named objects, in definition order (inspect)
  std::vector<std::string> loaded_files;                // meshes, CSV files: what `watch` watches
};

}  // namespace geofig::scene
