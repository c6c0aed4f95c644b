// Rendering scene files with one renderer: shared by render and watch.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "render/frame_writer.h"
#include "render/renderer.h"
#include "scene/figure.h"
#include "scene/loader.h"
#include "typeset/typesetter.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

struct RenderOptions {
  std::filesystem::path out_dir = "figures";
  std::optional<std::filesystem::path> out_file;  // -o FILE.png for one scene (resolve_output)
  // --size WxH (each side pixels or a length, 12cmx8cm) or --width L (a
  // length or a named page width; the height from the content).
  struct Size {
    scene::PageLength width, height;
    bool height_from_content = false;
    std::string given;  // as written, for animate's resume key
  };
  std::optional<Size> size;
  std::optional<double> dpi;
  render::Backend backend = render::Backend::osmesa;
  std::map<std::string, double> params;  // --param NAME=VALUE: fixes a scene parameter
  std::vector<scene::OutputFormat> formats;  // --format (or -o FILE.pdf): instead of the scene's
  vector::LabelGlyphs label_glyphs = vector::LabelGlyphs::outlines;  // --vector-labels outlines|text
};

// --format png|pdf|svg|pdf_tex (a comma-separated list), for the commands that write figures.
OptionSpec format_option_spec();
// Reads --format into o.formats; prints an error and returns false on a bad word.
bool read_format_option(const std::string& command, const Options& given, RenderOptions& o);

// Why these formats cannot be written together (pdf and pdf_tex both write
// FIG.pdf), or nullopt.
std::optional<std::string> formats_clash(const std::vector<scene::OutputFormat>& formats);

// The formats a scene is written in: -o FILE.pdf's or --format's, else the
// scene's `formats`, else PNG.
std::vector<scene::OutputFormat> formats_for(const scene::Figure& figure, const RenderOptions& o);

// The options render, watch, animate and check share: -o, --size, --dpi,
// --backend, --param, --vector-labels.
std::vector<OptionSpec> render_option_specs();

// Reads them into `o`; prints `geofig COMMAND: error: …` and returns false on a bad value.
bool read_render_options(const std::string& command, const Options& given, RenderOptions& o);

// A rendering command's start: parses `args` against `specs` (the shared
// options and its own), reads the shared ones into `o`, and checks that it got
// between `min_operands` and `max_operands` scene paths. Returns the exit
// status when the command is done already (help, a bad option), else nullopt.
std::optional<int> start_rendering_command(const std::string& command, const std::vector<OptionSpec>& specs,
                                           const Args& args, const char* help, size_t min_operands,
                                           size_t max_operands, Options& given, RenderOptions& o);

// Applies --size, --width and --dpi to an evaluated scene: a side given as a
// length keeps its length at another dpi. Throws SceneError (at the scene,
// naming the option) when its pixels are beyond the limits.
void apply_overrides(scene::Figure& f, const RenderOptions& o);

// `-` as a scene: its text is read from standard input; messages call it <stdin>.
inline constexpr const char* kStandardInput = "-";
inline const std::string kStandardInputName = "<stdin>";

// The scene files named: files as given, directories' *.yaml in name order,
// and `-` where the command can read standard input. Prints an error and
// returns nullopt for a path that does not exist.
std::optional<std::vector<std::filesystem::path>> collect_scenes(const std::vector<std::string>& paths,
                                                                  bool standard_input = false);

// The scene at `path`, or read from standard input for `-`. Throws SceneError.
scene::SceneDocument read_scene(const std::filesystem::path& path);

// -o FILE.png, FILE.pdf or FILE.svg (any case) names the file of the one
// scene rendered, in that format; refused (printed, false) when `scenes` is
// not one, or when --format asks for another. A directory (a name with no
// extension, or a directory that exists) is left as it is; any other
// extension (x.jpg) is refused, as no file of that format is written.
bool resolve_output(const std::string& command, size_t scenes, RenderOptions& o);

enum class Outcome { written, bad_input, environment };

// Where one rendered figure goes: its file, the PNG text it records, what to
// do once it is in place (print a line, count a frame), and what to add to an
// error message (" (frame 12)").
struct FrameTarget {
  std::filesystem::path file;
  scene::OutputFormat format = scene::OutputFormat::png;
  render::PngText text;
  std::function<void()> written;
  std::string context;
  vector::LabelGlyphs label_glyphs = vector::LabelGlyphs::outlines;  // a PDF's or SVG's
};

// pdf_tex: the PDF written beside FIG.pdf_tex, FIG.pdf.
std::filesystem::path pdf_beside(const std::filesystem::path& pdf_tex);

// GEOFIG_PROFILE is set: commands print where a figure's time went.
bool profiling();

// How often a figure was seen and passed through GL since this was made:
// counts, not times, so GEOFIG_PROFILE's line means the same on every machine
// (a test pins one view per panel and one set of passes per kind).
class FigureCounts {
 public:
  FigureCounts();
  // "2 views, 1 fit views, 1 raster passes, 1 surface passes"
  std::string summary() const;

 private:
  draw::ViewCounts views_;
  render::PassCounts passes_;
};

// The PNG's text with the figure's alt text, as PNG's own keywords (iTXt).
render::PngText with_alt_text(render::PngText text, const draw::DrawList& list);

// The vector back end's name for a vector output format (pdf or svg).
vector::Format vector_format_of(scene::OutputFormat format);

// The one path from an evaluated figure to its files, for render, watch and
// every frame of animate: the figure seen once (labels typeset, meshes loaded,
// one view per panel), the limits, at most one raster pass (for the PNG, or
// for the crop box a vector page shares with it) and one set of surface passes
// for all vector formats, their warnings, PNGs queued on `writer` and vector
// files written. Prints diagnostics; nothing is written for a figure that
// fails. Throws render::WriteError when a file cannot be written (one of
// these, or an earlier one of `writer`'s queue), for the command to report.
// `load_ms`: the scene's evaluation time, for GEOFIG_PROFILE. `messages`:
// where its diagnostics and warnings go (serve shows them in its page).
Outcome render_figure(const scene::Figure& figure, const std::vector<FrameTarget>& targets, render::Renderer& renderer,
                      const typeset::Typesetter& typesetter, render::FrameWriter& writer, double load_ms = 0,
                      std::FILE* messages = stderr);

// Loads, checks and renders one scene in each of its formats (PNGs queued on
// `writer`, vector files written at once). Prints
// diagnostics (file:line:col: error: …) and warnings to stderr. Nothing is
// written for a scene that fails. `files` receives the files it loaded,
// `outputs` the files it writes.
Outcome render_scene(const std::filesystem::path& scene, const RenderOptions& o, render::Renderer& renderer,
                     const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files = nullptr, std::vector<std::filesystem::path>* outputs = nullptr);

}  // namespace geofig::cli
