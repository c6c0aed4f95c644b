#include "cli/build_steps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

#include "cli/framing_warnings.h"
#include "cli/output_files.h"
#include "figure/figure_drawlist.h"
#include "render/atomic_file.h"
#include "scene/plane_view.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

std::string step_name(const std::string& stem, int step, int steps) {
  std::string k = std::to_string(step);
  k.insert(0, std::to_string(steps).size() - k.size(), '0');
  return stem + "-" + k;
}

std::vector<draw::SeenFigure> see_build_steps(const scene::SceneDocument& doc, const std::map<std::string, double>& params,
                                              const RenderOptions* o, const typeset::Typesetter& typesetter,
                                              std::vector<scene::Figure>* figures) {
  std::vector<scene::Figure> steps;
  int k = 1;
  try {
    for (; k <= doc.steps; ++k) {
      steps.push_back(scene::evaluate_scene(doc, params, 0, k));
      if (o) apply_overrides(steps.back(), *o);
    }
    k = 0;  // a label or a mesh: the same text in every step
    scene::agree_default_views(steps);  // one framing for every step: the plane's view in all or none
    std::vector<draw::SeenFigure> seen = figure::see_scene_steps(steps, typesetter);
    if (figures) *figures = std::move(steps);
    return seen;
  } catch (const scene::SceneError& e) {
    if (k == 0) throw;
    throw scene::SceneError(e.at(), e.message() + " (step " + std::to_string(k) + ")");
  }
}

namespace {

// `image`, cut by content_box to `box` of the uncropped image, as the pixels
// of the larger `page` (which holds `box`): paper where the cut left only
// paper, by the definition of that cut (and object id 0, the paper's).
render::Image uncropped_to(const render::Image& image, const render::PixelBox& box, const render::PixelBox& page,
                           const draw::Rgba& paper) {
  const auto byte = [](float v) { return uint8_t(std::lround(std::clamp(double(v), 0.0, 1.0) * 255)); };
  const uint8_t p[4] = {byte(paper.r), byte(paper.g), byte(paper.b), byte(paper.a)};
  render::Image out;
  out.width = page.width;
  out.height = page.height;
  out.rgba.resize(size_t(page.width) * size_t(page.height) * 4);
  for (size_t i = 0; i < out.rgba.size(); i += 4) std::copy_n(p, 4, &out.rgba[i]);
  for (int y = 0; y < box.height; ++y) {
    std::copy_n(image.pixel(0, y), size_t(box.width) * 4, out.pixel(box.x - page.x, box.y - page.y + y));
  }
  return out;
}

std::vector<uint32_t> uncropped_ids(const std::vector<uint32_t>& ids, const render::PixelBox& box, const render::PixelBox& page) {
  if (ids.empty()) return {};
  std::vector<uint32_t> out(size_t(page.width) * size_t(page.height), 0);
  for (int y = 0; y < box.height; ++y) {
    std::copy_n(&ids[size_t(y) * size_t(box.width)], size_t(box.width),
                &out[size_t(box.y - page.y + y) * size_t(page.width) + size_t(box.x - page.x)]);
  }
  return out;
}

}  // namespace

BuildRasters render_build_rasters(const std::vector<draw::SeenFigure>& steps, render::Renderer& renderer) {
  BuildRasters out;
  for (const draw::SeenFigure& s : steps) out.steps.push_back(renderer.render(s));
  if (out.steps.empty()) return out;
  // Each step is cut to its own content (or not cut at all); the page is the
  // box round them all, and each image is brought to it, paper where it had none.
  render::PixelBox& page = out.page;
  page = out.steps.front().crop;
  for (const render::RenderResult& r : out.steps) {
    const int x1 = std::max(page.x + page.width, r.crop.x + r.crop.width);
    const int y1 = std::max(page.y + page.height, r.crop.y + r.crop.height);
    page.x = std::min(page.x, r.crop.x);
    page.y = std::min(page.y, r.crop.y);
    page.width = x1 - page.x;
    page.height = y1 - page.y;
  }
  for (size_t k = 0; k < steps.size(); ++k) {
    render::RenderResult& r = out.steps[k];
    if (r.crop.x == page.x && r.crop.y == page.y && r.crop.width == page.width && r.crop.height == page.height) continue;
    r.image = uncropped_to(r.image, r.crop, page, steps[k].list.background);
    r.object_ids = uncropped_ids(r.object_ids, r.crop, page);
    r.crop = page;
  }
  return out;
}

namespace {

// Where each format of the build goes: the PDF one file, PNG and SVG one per step.
std::vector<std::filesystem::path> build_files(const std::filesystem::path& path, const RenderOptions& o,
                                               scene::OutputFormat format, int steps) {
  const std::string stem = o.out_file ? o.out_file->stem().string() : path == kStandardInput ? "stdin" : path.stem().string();
  const std::filesystem::path& dir = o.out_dir;  // -o FILE: its folder (resolve_output)
  const std::string extension = scene::format_name(format);
  if (format == scene::OutputFormat::pdf) return {o.out_file ? *o.out_file : o.out_dir / (stem + ".pdf")};
  std::vector<std::filesystem::path> files;
  for (int k = 1; k <= steps; ++k) files.push_back(dir / (step_name(stem, k, steps) + "." + extension));
  return files;
}

// The lines of a beamer frame that show the build a step per overlay: each
// \includegraphics<k> is shown on slide k only, all in the same place.
void print_beamer_lines(const std::vector<std::filesystem::path>& pdf, const std::vector<std::filesystem::path>& png) {
  for (size_t k = 0; k < (pdf.empty() ? png.size() : size_t(0)); ++k) {
    std::printf("\\includegraphics<%zu>{%s}\n", k + 1, png[k].string().c_str());
  }
  if (pdf.empty()) return;
  // The steps are the PDF's pages: one line per step, the page of that step.
  for (size_t k = 0; k < pdf.size(); ++k) std::printf("\\includegraphics<%zu>[page=%zu]{%s}\n", k + 1, k + 1, pdf[k].string().c_str());
}

}  // namespace

Outcome render_build(const std::filesystem::path& path, const scene::SceneDocument& doc, const RenderOptions& o,
                     render::Renderer& renderer, const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files, std::vector<std::filesystem::path>* outputs) {
  const std::string shown = path == kStandardInput ? kStandardInputName : path.string();
  std::vector<scene::Figure> figures;
  std::vector<draw::SeenFigure> steps;
  try {
    steps = see_build_steps(doc, o.params, &o, typesetter, &figures);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.formatted().c_str());
    return Outcome::bad_input;
  }
  if (files) {
    for (const scene::Figure& f : figures) {
      for (const std::string& l : f.loaded_files) {
        if (std::find(files->begin(), files->end(), l) == files->end()) files->push_back(l);
      }
    }
  }
  const std::vector<scene::OutputFormat> formats = formats_for(figures.front(), o);
  const auto has = [&](scene::OutputFormat f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
  if (has(scene::OutputFormat::pdf_tex)) {
    // One overlay a page would need a LaTeX picture per step; a build's labels
    // are set by geofig, on the pages of its PDF.
    std::fprintf(stderr, "%s: error: a build of steps is written as pdf, png or svg, not pdf_tex\n", shown.c_str());
    return Outcome::bad_input;
  }
  for (size_t k = 0; k < steps.size(); ++k) {
    auto why = render::check_limits(steps[k].list, renderer.settings());
    if (!why && formats != std::vector{scene::OutputFormat::png}) why = vector::check_vector_limits(steps[k].list);
    if (why) {
      std::fprintf(stderr, "%s: error: %s (step %zu)\n", shown.c_str(), why->c_str(), k + 1);
      return Outcome::bad_input;
    }
  }
  // A label no framing shows whole: the fit's note, once, in the first step
  // that shows it cut (the steps share one framing), and for it no step's
  // "is clipped" besides.
  const std::set<int> framed = framed_labels(steps);
  const auto step_suffix = [&](size_t k) { return steps.size() > 1 ? " (step " + std::to_string(k + 1) + ")" : std::string(); };
  const auto warn = [&](const std::vector<std::string>& warnings, size_t k) {
    for (const auto& w : without_framed_clips(warnings, steps[k].list, framed)) {
      std::fprintf(stderr, "%s: warning: %s%s\n", shown.c_str(), w.c_str(), step_suffix(k).c_str());
    }
  };
  for (size_t k = 0; k < steps.size(); ++k) print_framing_notes(steps[k], shown, step_suffix(k), stderr);
  std::vector<std::filesystem::path> pdf_file, png_files;
  try {
    // The page every step shares: rasterised when a PNG is asked for or the
    // canvas is cut to the content; otherwise the whole canvas, no raster pass.
    const draw::DrawList& first = steps.front().list;
    BuildRasters rasters;
    rasters.page = render::PixelBox{0, 0, first.width_px, first.height_px};
    if (has(scene::OutputFormat::png) || first.crop_margin_px) rasters = render_build_rasters(steps, renderer);
    for (const scene::OutputFormat format : formats) {
      const std::vector<std::filesystem::path> out = build_files(path, o, format, int(steps.size()));
      if (outputs) outputs->insert(outputs->end(), out.begin(), out.end());
      const auto announce = [&shown](const std::filesystem::path& f) {
        return [line = shown + " -> " + f.string()] { std::printf("%s\n", line.c_str()); };
      };
      if (format == scene::OutputFormat::png) {
        for (size_t k = 0; k < steps.size(); ++k) {
          warn(rasters.steps[k].warnings, k);
          writer.submit(out[k], std::move(rasters.steps[k].image), first.dpi, with_alt_text({}, steps[k].list), announce(out[k]));
        }
        png_files = out;
      } else if (format == scene::OutputFormat::pdf) {
        vector::PdfPages pages;
        for (size_t k = 0; k < steps.size(); ++k) {
          const auto warnings = pages.add(steps[k], renderer, rasters.page, o.label_glyphs);
          if (!has(scene::OutputFormat::png)) warn(warnings, k);  // else the PNG's own
        }
        render::write_file_atomically(out.front(), pages.finish());
        announce(out.front())();
        pdf_file = std::vector<std::filesystem::path>(steps.size(), out.front());
      } else {
        for (size_t k = 0; k < steps.size(); ++k) {
          auto page = vector::render_vector_figures(steps[k], renderer, {vector::Format::svg}, rasters.page, {o.label_glyphs});
          if (!has(scene::OutputFormat::png) && !has(scene::OutputFormat::pdf)) warn(page.front().warnings, k);
          render::write_file_atomically(out[k], page.front().bytes);
          announce(out[k])();
        }
      }
    }
  } catch (const render::WriteError&) {
    throw;  // the command reports it, as for every figure
  } catch (const std::runtime_error& e) {  // the renderer, Cairo
    std::fprintf(stderr, "%s: error: %s\n", shown.c_str(), e.what());
    return Outcome::environment;
  }
  writer.finish();  // the PNGs in place before the lines that include them
  print_beamer_lines(pdf_file, png_files);
  return Outcome::written;
}

}  // namespace geofig::cli
