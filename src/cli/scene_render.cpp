#include "cli/scene_render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/build_steps.h"
#include "cli/framing_warnings.h"
#include "cli/output_files.h"
#include "figure/figure_drawlist.h"
#include "render/atomic_file.h"
#include "scene/loader.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

void apply_overrides(scene::Figure& f, const RenderOptions& o) {
  if (!o.size && !o.dpi) return;
  if (o.dpi) f.dpi = *o.dpi;
  if (o.size) {
    const bool cut = o.size->height_from_content;
    // --width: the canvas keeps the scene's proportions, and its rows are cut to the content.
    const double aspect = double(f.height_px) / double(f.width_px);
    f.width = o.size->width;
    f.height = cut ? scene::PageLength{aspect * f.width.value, f.width.physical} : o.size->height;
    f.height_from_content = cut;
    if (cut && !f.crop_margin_px) f.crop_margin_px = 2.0 / 25.4 * f.dpi;
    // --size: both sides as given; a scene's width alone no longer cuts its rows, its crop: content still cuts.
    if (!cut && !f.crop_asked) f.crop_margin_px.reset();
  }
  const std::string option = o.size ? (o.size->height_from_content ? "--width " : "--size ") + o.size->given : "--dpi";
  const auto fail = [&](const std::string& why) {
    throw scene::SceneError(scene::Position{f.file, 0, 0}, option + " at " + std::to_string(int(std::lround(f.dpi))) + " dpi: " + why);
  };
  if (auto why = scene::side_in_pixels(f.width, f.dpi, f.width_px)) fail(*why);
  if (auto why = scene::side_in_pixels(f.height, f.dpi, f.height_px)) fail(*why);
  if (auto why = scene::image_area_problem(f.width_px, f.height_px)) fail(*why);
}

std::optional<std::vector<std::filesystem::path>> collect_scenes(const std::vector<std::string>& paths,
                                                                  bool standard_input) {
  std::vector<std::filesystem::path> out;
  for (const auto& a : paths) {
    const std::filesystem::path p(a);
    std::error_code ec;
    if (a == kStandardInput) {
      if (!standard_input || std::count(paths.begin(), paths.end(), a) > 1) {
        std::fprintf(stderr, "-: error: %s\n", standard_input ? "standard input can be read only once"
                                                               : "this command cannot read a scene from standard input");
        return std::nullopt;
      }
      out.push_back(p);
    } else if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> dir;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") dir.push_back(e.path());
      }
      std::sort(dir.begin(), dir.end());
      out.insert(out.end(), dir.begin(), dir.end());
    } else if (std::filesystem::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      std::fprintf(stderr, "%s: error: no such scene file or directory\n", a.c_str());
      return std::nullopt;
    }
  }
  return out;
}

scene::SceneDocument read_scene(const std::filesystem::path& path) {
  if (path != kStandardInput) return scene::parse_scene(path.string());
  std::stringstream text;
  text << std::cin.rdbuf();
  return scene::parse_scene_text(text.str(), kStandardInputName);
}

OptionSpec format_option_spec() { return {"--format", "", "png|pdf|svg|pdf_tex"}; }

bool read_format_option(const std::string& command, const Options& given, RenderOptions& o) {
  const auto v = given.value("--format");
  if (!v) return true;
  std::stringstream words(*v);
  std::string w;
  while (std::getline(words, w, ',')) {
    const auto f = scene::format_named(w);
    if (!f) {
      report_error(command, "--format " + *v + ": unknown format '" + w + "' (" + scene::kFormatWords + ")");
      return false;
    }
    if (std::find(o.formats.begin(), o.formats.end(), *f) == o.formats.end()) o.formats.push_back(*f);
  }
  if (o.formats.empty()) {
    report_error(command, "--format needs a format (" + std::string(scene::kFormatWords) + ")");
    return false;
  }
  if (auto why = formats_clash(o.formats)) {
    report_error(command, "--format " + *v + ": " + *why);
    return false;
  }
  return true;
}

std::optional<std::string> formats_clash(const std::vector<scene::OutputFormat>& formats) {
  const auto has = [&](scene::OutputFormat f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
  if (has(scene::OutputFormat::pdf) && has(scene::OutputFormat::pdf_tex)) {
    return std::string("pdf and pdf_tex both write FIG.pdf (pdf_tex's without its labels); ask for one of them");
  }
  return std::nullopt;
}

std::vector<scene::OutputFormat> formats_for(const scene::Figure& figure, const RenderOptions& o) {
  if (!o.formats.empty()) return o.formats;
  if (!figure.formats.empty()) return figure.formats;
  return {scene::OutputFormat::png};
}

bool resolve_output(const std::string& command, size_t scenes, RenderOptions& o) {
  const auto format = format_of_file(o.out_dir);
  if (!format) {
    // A directory: one with no extension, or one that is there already.
    std::error_code ec;
    return std::filesystem::is_directory(o.out_dir, ec) ||
           !refuse_unknown_format(command, o.out_dir, "; a directory whose name has a dot: end it with /");
  }
  if (!o.formats.empty() && (o.formats.size() != 1 || o.formats[0] != *format)) {
    report_error(command, "-o " + o.out_dir.string() + " names a " + scene::format_name(*format) +
                              " file, but --format asks for another; give a directory for several formats");
    return false;
  }
  o.formats = {*format};
  if (scenes != 1) {
    report_error(command, "-o " + o.out_dir.string() + " names one file, but " + std::to_string(scenes) +
                              " scenes are rendered; give a directory");
    return false;
  }
  o.out_file = o.out_dir;
  o.out_dir = folder_of(*o.out_file);
  return true;
}

bool profiling() { return std::getenv("GEOFIG_PROFILE") != nullptr; }

FigureCounts::FigureCounts() : views_(draw::view_counts()), passes_(render::pass_counts()) {}

std::string FigureCounts::summary() const {
  const draw::ViewCounts v = draw::view_counts();
  const render::PassCounts p = render::pass_counts();
  return std::to_string(v.views - views_.views) + " views, " + std::to_string(v.fits - views_.fits) + " fit views, " +
         std::to_string(p.raster - passes_.raster) + " raster passes, " + std::to_string(p.surfaces - passes_.surfaces) +
         " surface passes";
}

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// GEOFIG_PROFILE=1: where one scene's time went, on stderr, so that a slow
// figure can be understood without a profiler.
void print_profile(const std::string& scene, double load_ms, double drawlist_ms,
                   const std::vector<std::pair<std::string, double>>& phases, const FigureCounts& counts) {
  if (!profiling()) return;
  std::fprintf(stderr, "%s: profile: load %.1f ms, drawlist %.1f ms", scene.c_str(), load_ms, drawlist_ms);
  for (const auto& [phase, ms] : phases) std::fprintf(stderr, ", %s %.1f ms", phase.c_str(), ms);
  std::fprintf(stderr, "; counts: %s\n", counts.summary().c_str());
}
}  // namespace

render::PngText with_alt_text(render::PngText text, const draw::DrawList& list) {
  if (!list.alt_title.empty()) text["Title"] = list.alt_title;
  if (!list.alt_description.empty()) text["Description"] = list.alt_description;
  return text;
}

vector::Format vector_format_of(scene::OutputFormat format) {
  switch (format) {
    case scene::OutputFormat::pdf: return vector::Format::pdf;
    case scene::OutputFormat::pdf_tex: return vector::Format::pdf_tex;
    case scene::OutputFormat::png:  // not a vector format: its callers never ask
    case scene::OutputFormat::svg: break;
  }
  return vector::Format::svg;
}

std::filesystem::path pdf_beside(const std::filesystem::path& pdf_tex) {
  std::filesystem::path pdf = pdf_tex;
  return pdf.replace_extension(".pdf");
}

Outcome render_figure(const scene::Figure& figure, const std::vector<FrameTarget>& targets, render::Renderer& renderer,
                      const typeset::Typesetter& typesetter, render::FrameWriter& writer, double load_ms,
                      std::FILE* messages) {
  const std::string& scene = figure.file;
  const std::string context = targets.empty() ? std::string() : targets.front().context;
  const FigureCounts counts;
  draw::SeenFigure seen;
  double drawlist_ms = 0;
  try {
    const auto t = Clock::now();
    seen = figure::see_scene_figure(figure, typesetter);
    drawlist_ms = ms_since(t);
  } catch (const scene::SceneError& e) {  // a label or a mesh
    std::fprintf(messages, "%s%s\n", e.formatted().c_str(), context.c_str());
    return Outcome::bad_input;
  }
  if (auto why = render::check_limits(seen.list, renderer.settings())) {
    std::fprintf(messages, "%s: error: %s%s\n", scene.c_str(), why->c_str(), context.c_str());
    return Outcome::bad_input;
  }
  const bool any_vector = std::any_of(targets.begin(), targets.end(),
                                      [](const FrameTarget& t) { return t.format != scene::OutputFormat::png; });
  if (auto why = any_vector ? vector::check_vector_limits(seen.list) : std::nullopt) {
    std::fprintf(messages, "%s: error: %s%s\n", scene.c_str(), why->c_str(), context.c_str());
    return Outcome::bad_input;  // before any file of the figure is written
  }
  const FrameTarget* png = nullptr;
  std::vector<const FrameTarget*> vector_targets;
  std::vector<vector::Format> vector_formats;
  vector::VectorOptions vector_options;
  for (const FrameTarget& t : targets) {
    if (t.format == scene::OutputFormat::png) {
      png = &t;
    } else {
      vector_targets.push_back(&t);
      vector_formats.push_back(vector_format_of(t.format));
      vector_options.glyphs = t.label_glyphs;
      if (t.format == scene::OutputFormat::pdf_tex) vector_options.pdf_name = pdf_beside(t.file).filename().string();
    }
  }
  // A label no framing shows whole: the fit's note, at the place of its item, for it.
  const std::set<int> framed = framed_labels({&seen, 1});
  const auto warn = [&](const std::vector<std::string>& warnings) {
    for (const auto& w : without_framed_clips(warnings, seen.list, framed)) {
      std::fprintf(messages, "%s: warning: %s\n", scene.c_str(), w.c_str());
    }
  };
  print_framing_notes(seen, scene, context, messages);
  std::vector<std::pair<std::string, double>> phases;
  try {
    std::optional<render::PixelBox> crop;
    if (png) {
      auto result = renderer.render(seen);
      phases = result.timings;
      warn(result.warnings);
      crop = result.crop;
      // Announced (by `written`) once the file is in place: a write that fails
      // (a full disk) reports its error instead, never a success line.
      writer.submit(png->file, std::move(result.image), seen.list.dpi, with_alt_text(png->text, seen.list), png->written);
    }
    if (!vector_targets.empty()) {
      const auto t = Clock::now();
      auto pages = vector::render_vector_figures(seen, renderer, vector_formats, crop, vector_options);
      for (size_t k = 0; k < pages.size(); ++k) {
        if (k == 0) {  // the labels' warnings are the PNG's own
          if (!png) warn(pages[k].warnings);
          phases.insert(phases.end(), pages[k].timings.begin(), pages[k].timings.end() - 1);
        }
        phases.push_back({std::string(scene::format_name(vector_targets[k]->format)) + " page", pages[k].timings.back().second});
        if (vector_targets[k]->format == scene::OutputFormat::pdf_tex) {
          // Both files or neither: the overlay names the PDF it lays its labels over.
          const std::string& tex = pages[k].latex_overlay;
          render::write_files_atomically({{pdf_beside(vector_targets[k]->file), pages[k].bytes},
                                          {vector_targets[k]->file, std::vector<uint8_t>(tex.begin(), tex.end())}});
        } else {
          render::write_file_atomically(vector_targets[k]->file, pages[k].bytes);
        }
        if (vector_targets[k]->written) vector_targets[k]->written();
      }
      phases.push_back({"vector in all", ms_since(t)});
    }
  } catch (const render::WriteError&) {
    // A file that cannot be written — this one, or an earlier PNG that the
    // writer's queue rethrows — is the command's error, reported by it in the
    // same words for every format (`geofig render: error: cannot write …`).
    throw;
  } catch (const std::runtime_error& e) {  // the renderer, Cairo
    std::fprintf(messages, "%s: error: %s\n", scene.c_str(), e.what());
    return Outcome::environment;
  }
  print_profile(scene, load_ms, drawlist_ms, phases, counts);
  return Outcome::written;
}

Outcome render_scene(const std::filesystem::path& path, const RenderOptions& o, render::Renderer& renderer,
                     const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files, std::vector<std::filesystem::path>* outputs) {
  scene::Figure figure;
  const auto t0 = Clock::now();
  const bool from_stdin = path == kStandardInput;
  try {
    const scene::SceneDocument doc = read_scene(path);
    if (doc.steps > 0) return render_build(path, doc, o, renderer, typesetter, writer, files, outputs);
    figure = scene::evaluate_scene(doc, o.params);
    apply_overrides(figure, o);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.formatted().c_str());
    return Outcome::bad_input;
  }
  const double load_ms = ms_since(t0);
  if (files) *files = figure.loaded_files;
  const std::string shown = from_stdin ? kStandardInputName : path.string();
  std::vector<FrameTarget> targets;
  const auto formats = formats_for(figure, o);
  if (auto why = formats_clash(formats)) {
    std::fprintf(stderr, "%s: error: formats: %s\n", shown.c_str(), why->c_str());
    return Outcome::bad_input;
  }
  for (const scene::OutputFormat format : formats) {
    const auto out = o.out_file ? *o.out_file
                                : o.out_dir / ((from_stdin ? "stdin" : path.stem().string()) + "." + scene::format_name(format));
    const std::string line = shown + " -> " + (format == scene::OutputFormat::pdf_tex ? pdf_beside(out).string() + ", " : "") + out.string();
    targets.push_back({out, format, {}, [line] { std::printf("%s\n", line.c_str()); }, "", o.label_glyphs});
    if (outputs) {
      if (format == scene::OutputFormat::pdf_tex) outputs->push_back(pdf_beside(out));
      outputs->push_back(out);
    }
  }
  return render_figure(figure, targets, renderer, typesetter, writer, load_ms);
}

}  // namespace geofig::cli
