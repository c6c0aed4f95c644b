#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "cli/build_steps.h"
#include "cli/commands.h"
#include "cli/golden_locations.h"
#include "cli/output_files.h"
#include "cli/scene_render.h"
#include "figure/figure_drawlist.h"
#include "golden/manifest.h"
#include "golden/report.h"
#include "cli/vector_raster.h"
#include "scene/loader.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

namespace {

constexpr const char* kCheckHelp =
    "usage: geofig check SCENE... --golden DIR [--report DIR] [--against SCENE] [--format png|pdf|svg]\n"
    "                    [--backend osmesa|egl]\n"
    "\n"
    "Renders each scene (an animated one at frame 0) and compares it with DIR/<stem>.png on decoded\n"
    "pixels (each step k of a build, figure: {steps: N}, with DIR/<stem>-<k>.png): an approved digest\n"
    "(DIR/<stem>.digests) passes at once; otherwise a tolerant comparison\n"
    "classes each pixel as noise, shift or real, and each object of the scene is judged against its\n"
    "own coverage (DIR/<stem>.ids.png holds the golden's objects). On failure it writes, under the\n"
    "report directory (default check-report/), the actual and expected images, an amplified\n"
    "difference, a class map, the findings and report.json per scene, and index.html for the run.\n"
    "A missing golden fails and writes the candidate. --against compares with another scene's\n"
    "rendering instead of a golden. A PDF or SVG format (--format pdf,svg, or the scene's formats)\n"
    "checks the vector figure too: rasterized at the figure's dpi (pdftocairo, rsvg-convert), it must\n"
    "match the same PNG golden within the vector tier, which allows for another rasterizer's\n"
    "anti-aliasing along each object's edges, or have a raster digest approved by `geofig accept\n"
    "<stem>.pdf`. pdf_tex is not checked: its labels are the document's. Exit 0 when all pass, 1 when\n"
    "any fails, 2 on environment failure.\n";

struct Rendered {
  std::string name;  // its golden's: the scene's stem, or step_name's for a step of a build
  golden::Pixels pixels;
  std::vector<uint32_t> ids;
  std::map<int, std::string> names;
  draw::SeenFigure figure;
  render::PixelBox crop;                     // of the PNG: a vector page shows the same pixels
  std::vector<scene::OutputFormat> formats;  // the scene's own
};

// The scene rendered as check sees it: one figure, or each step of a build
// (a golden per step, all on the page box the steps share).
std::optional<std::vector<Rendered>> render_for_check(const std::filesystem::path& path, render::Renderer& renderer,
                                                      const typeset::Typesetter& t, std::string& error) {
  try {
    const scene::SceneDocument doc = scene::parse_scene(path.string());
    std::vector<scene::Figure> figures;
    std::vector<draw::SeenFigure> seen;
    if (doc.steps > 0) {
      seen = see_build_steps(doc, {}, nullptr, t, &figures);
    } else {
      figures.push_back(scene::evaluate_scene(doc, {}, 0));
      seen.push_back(figure::see_scene_figure(figures.front(), t));
    }
    for (const draw::SeenFigure& s : seen) {
      if (auto why = render::check_limits(s.list, renderer.settings())) {
        error = path.string() + ": error: " + *why;
        return std::nullopt;
      }
    }
    BuildRasters rasters = render_build_rasters(seen, renderer);
    std::vector<Rendered> out;
    for (size_t k = 0; k < seen.size(); ++k) {
      render::RenderResult& r = rasters.steps[k];
      const std::string stem = path.stem().string();
      out.push_back(Rendered{doc.steps > 0 ? step_name(stem, int(k + 1), doc.steps) : stem,
                             golden::Pixels{r.image.width, r.image.height, std::move(r.image.rgba)}, std::move(r.object_ids),
                             seen[k].list.object_names, std::move(seen[k]), r.crop, figures[k].formats});
    }
    return out;
  } catch (const scene::SceneError& e) {
    error = e.formatted();
    return std::nullopt;
  }
}

// Threshold overrides in the manifest: `override KEY VALUE reason…`; one without a reason is refused.
bool read_overrides(const std::filesystem::path& manifest, golden::Thresholds& t, std::string& error) {
  std::ifstream in(manifest);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ss(line);
    std::string word, key, reason;
    double value = 0;
    if (!(ss >> word) || word != "override") continue;
    if (!(ss >> key >> value) || !std::getline(ss, reason) || reason.find_first_not_of(' ') == std::string::npos) {
      error = manifest.string() + ":" + std::to_string(n) + ": error: an override is `override KEY VALUE why`, and says why";
      return false;
    }
    if (key == "noise_delta") t.noise_delta = int(value);
    else if (key == "max_shift_fraction") t.max_shift_fraction = value;
    else if (key == "max_real_pixels") t.max_real_pixels = long(value);
    else if (key == "vector_max_real_pixels") t.vector_max_real_pixels = long(value);
    else if (key == "vector_object_real_fraction") t.vector_object_real_fraction = value;
    else {
      error = manifest.string() + ":" + std::to_string(n) + ": error: unknown threshold '" + key + "'";
      return false;
    }
  }
  return true;
}

std::string environment(const render::Renderer& r) {
  std::string cpu = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  return r.info().renderer + ", " + r.info().version + ", " + cpu;
}

}  // namespace

int check_command(const Args& args) {
  std::vector<OptionSpec> specs = render_option_specs();
  for (auto& s : GoldenLocations::specs()) specs.push_back(s);
  specs.push_back({"--against", "", "SCENE"});
  specs.push_back(format_option_spec());
  Options given;
  RenderOptions o;
  if (auto done = start_rendering_command("check", specs, args, kCheckHelp, 1, SIZE_MAX, given, o)) return *done;
  if (!read_format_option("check", given, o)) return 1;
  GoldenLocations at;
  at.read(given);
  std::optional<std::filesystem::path> against;
  if (auto v = given.value("--against")) against = *v;
  const std::vector<std::string>& inputs = given.operands;
  if (at.golden_dir.empty() && !against) {
    std::fprintf(stderr, "geofig check: error: name the goldens with --golden DIR (or compare --against a scene)\n");
    return 1;
  }
  const auto scenes = collect_scenes(inputs);
  if (!scenes) return 1;
  try {
    const typeset::Typesetter typesetter;
    render::RenderSettings settings;
    settings.object_ids = true;
    render::Renderer renderer(o.backend, settings);
    const std::string env = environment(renderer);
    std::vector<golden::SceneResult> results;
    std::optional<Rendered> reference;
    if (against) {
      std::string error;
      auto renderings = render_for_check(*against, renderer, typesetter, error);
      if (!renderings) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
      }
      reference = std::move(renderings->back());  // a build: its last step, everything shown
    }
    for (const auto& path : *scenes) {
      std::string error;
      const FigureCounts counts;
      auto renderings = render_for_check(path, renderer, typesetter, error);
      if (!renderings) {
        golden::SceneResult scene_result;
        scene_result.name = path.stem().string();
        scene_result.scene = path.string();
        scene_result.status = golden::Status::error;
        scene_result.message = error;
        std::fprintf(stderr, "%s\n", error.c_str());
        results.push_back(scene_result);
        continue;
      }
      for (const Rendered& rendering : *renderings) {  // each step of a build against its own golden
        const Rendered* actual = &rendering;
        golden::SceneResult scene_result;
        scene_result.name = actual->name;
        scene_result.scene = path.string();
        std::optional<golden::Pixels> expected;
        std::vector<uint32_t> expected_ids;
        std::map<int, std::string> expected_names;
        golden::Thresholds thresholds;
        std::set<std::string> approved;
        if (against) {
          expected = reference->pixels;
          expected_ids = reference->ids;
          expected_names = reference->names;
        } else {
          const auto png = at.golden_dir / (scene_result.name + ".png");
          const auto manifest = at.golden_dir / (scene_result.name + ".digests");
          if (!std::filesystem::exists(png)) {
            scene_result.status = golden::Status::missing_golden;
            scene_result.message = "no golden " + png.string() + "; the candidate is in the report";
          } else {
            approved = golden::read_approved_digests(manifest);
            if (!read_overrides(manifest, thresholds, error)) {
              std::fprintf(stderr, "%s\n", error.c_str());
              return 1;
            }
            expected = golden::read_png(png, &error);
            if (!expected) {
              scene_result.status = golden::Status::error;
              scene_result.message = error;
            }
            if (auto ids = golden::read_png(at.golden_dir / (scene_result.name + ".ids.png"))) expected_ids = golden::pixels_to_ids(*ids);
            expected_names = golden::read_names(at.golden_dir / (scene_result.name + ".names.txt"));
          }
        }
        // The PNG first, always: the vector formats are judged against its golden.
        std::vector<scene::OutputFormat> formats{scene::OutputFormat::png};
        // pdf_tex's labels are the document's, set by LaTeX: nothing geofig can hold to its golden.
        for (const auto f : o.formats.empty() ? actual->formats : o.formats) {
          if (f != scene::OutputFormat::png && f != scene::OutputFormat::pdf_tex) formats.push_back(f);
        }
        // Every vector format from one set of surface passes, on the PNG's crop box.
        std::vector<vector::Format> vector_formats;
        for (const auto f : formats) {
          if (f != scene::OutputFormat::png) vector_formats.push_back(vector_format_of(f));
        }
        if (auto why = vector_formats.empty() ? std::nullopt : vector::check_vector_limits(actual->figure.list)) {
          scene_result.status = golden::Status::error;
          scene_result.message = path.string() + ": error: " + *why;
          std::fprintf(stderr, "%s\n", scene_result.message.c_str());
          results.push_back(scene_result);
          continue;
        }
        const auto vector_pages = vector::render_vector_figures(actual->figure, renderer, vector_formats, actual->crop,
                                                                {o.label_glyphs});
        if (profiling()) std::fprintf(stderr, "%s: profile: counts: %s\n", path.string().c_str(), counts.summary().c_str());
        for (size_t k = 0; k < formats.size(); ++k) {
          const scene::OutputFormat format = formats[k];
          golden::SceneResult r = scene_result;
          const bool vector_format = format != scene::OutputFormat::png;
          r.vector = vector_format;  // before the report is written: report.json records it
          golden::Pixels pixels;
          if (vector_format) {
            // Named for its file (`fig.pdf`). Held to the vector tier against the
            // PNG's golden, or passed at once by a digest of its own raster that
            // `geofig accept fig.pdf` approved in the same manifest.
            r.name += std::string(".") + scene::format_name(format);
            const vector::VectorResult& bytes = vector_pages.at(k - 1);  // formats[0] is the PNG
            auto raster = rasterize_vector(bytes.bytes, format, bytes.width_px, bytes.height_px, error);
            if (!raster) {
              std::fprintf(stderr, "geofig check: error: %s\n", error.c_str());
              return 2;
            }
            pixels = std::move(*raster);
          } else {
            pixels = actual->pixels;
          }
          const golden::Thresholds tier = vector_format ? golden::vector_thresholds(thresholds) : thresholds;
          r.digest = golden::digest(pixels);
          r.pixels = long(pixels.width) * pixels.height;
          r.exact = approved.count(r.digest);
          golden::Comparison c;
          if (expected && !r.exact && r.status == golden::Status::passed) {
            c = vector_format ? golden::compare_vector(pixels, *expected, actual->ids, expected_ids, tier)
                              : golden::compare(pixels, *expected, tier);
            r.noise = c.noise;
            r.shift = c.shift;
            r.real = c.real;
            if (!c.size_matches) {
              r.status = golden::Status::failed;
              r.message = "the image is " + std::to_string(pixels.width) + "x" + std::to_string(pixels.height) +
                          ", the golden " + std::to_string(expected->width) + "x" + std::to_string(expected->height);
            } else {
              // A vector raster's objects are the PNG's: the same plan drew them.
              r.objects = golden::find_objects(c, actual->ids, actual->names, expected_ids, expected_names,
                                               vector_format ? golden::vector_object_budget(tier) : golden::ObjectBudget{});
              bool object_failed = false;
              for (const auto& f : r.objects) object_failed |= f.verdict != golden::Verdict::unchanged;
              if (!c.passes(tier, r.pixels) || object_failed) {
                r.status = golden::Status::failed;
                r.message = std::to_string(c.real) + " real and " + std::to_string(c.shift) + " shifted pixels";
                for (const std::string& finding : golden::finding_sentences(r.objects)) r.message += "; " + finding;
              }
            }
          }
          if (r.status == golden::Status::passed) {
            if (vector_format) {
              if (r.exact) std::printf("PASS %s (exact: its raster's digest is approved)\n", r.name.c_str());
              else std::printf("PASS %s (within the vector tier: %ld shifted, %ld real pixels)\n", r.name.c_str(), r.shift, r.real);
            } else {
              std::printf("PASS %s%s\n", r.name.c_str(), r.exact ? " (exact)" : " (within tolerance)");
            }
            golden::remove_scene_report(at.report_dir, r.name);  // a failure of an earlier run is stale now
          } else {
            std::printf("FAIL %s: %s\n", r.name.c_str(), r.message.c_str());
            // The folders the report is written into: the run's and the scene's.
            if (!prepare_output_directory("check", at.report_dir) || !prepare_output_directory("check", at.report_dir / r.name)) {
              return 2;
            }
            golden::write_scene_report(at.report_dir, r, pixels, actual->ids, actual->names, expected ? &*expected : nullptr,
                                       expected && !r.exact ? &c : nullptr);
          }
          results.push_back(std::move(r));
        }
      }
    }
    const bool failed = std::any_of(results.begin(), results.end(),
                                    [](const golden::SceneResult& x) { return x.status != golden::Status::passed; });
    if (failed) {
      golden::write_run_report(at.report_dir, results, at.golden_dir, env);
      std::ofstream(at.environment_file()) << env << "\n";
      std::printf("report: %s\n", (at.report_dir / "index.html").string().c_str());
      std::string names;
      for (const auto& r : results) {
        if ((r.status == golden::Status::failed || r.status == golden::Status::missing_golden)) names += " " + r.name;
      }
      if (!names.empty() && !against) {
        std::printf("after looking at the report, accept with:\n  geofig accept%s --golden %s --report %s --reason \"...\"\n",
                    names.c_str(), at.golden_dir.string().c_str(), at.report_dir.string().c_str());
      }
    } else {
      golden::remove_run_report(at.report_dir);
    }
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geofig check: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace geofig::cli
