#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>

#include "cli/animation_pages.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/output_files.h"
#include "cli/scene_render.h"
#include "cli/subprocess.h"
#include "cli/video_encoding.h"
#include "cli/whole_numbers.h"
#include "base/limits.h"
#include "base/process_profile.h"
#include "render/atomic_file.h"
#include "render/context.h"
#include "render/png.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {

constexpr const char* kAnimateHelp =
    "usage: geofig animate SCENE -o DIR [--frames A:B] [--shard K/N] [--jobs J] [--video FILE] [--format png|pdf]\n"
    "                      [--size WxH | --width LENGTH] [--dpi N] [--backend osmesa|egl]\n"
    "\n"
    "Renders the frames of the scene's `animate:` block into DIR/<stem>-0000.png…, in one process\n"
    "with one GL context, encoding PNGs on a second thread.\n"
    "  --frames A:B   only frames A to B (0-based, inclusive)\n"
    "  --shard K/N    only the frames k with k mod N = K (0 <= K < N): N machines split a batch\n"
    "                 with no coordination (a Slurm array task, a Kubernetes indexed Job...)\n"
    "  --jobs J       J processes on this machine, each a shard\n"
    "  --format pdf   the frames as the pages of one PDF, DIR/<stem>.pdf, for LaTeX's animate\n"
    "                 package (\\animategraphics, printed); vector pages as render writes them\n"
    "  --video FILE   then joins all the frames into a video with ffmpeg (when it is installed),\n"
    "                 by its extension: .mp4 (H.264), .webm (VP9), .gif (a palette from the frames),\n"
    "                 .apng (lossless); GIF and APNG loop when the animation does,\n"
    "                 written beside FILE and renamed over it once whole: a failed one leaves none\n"
    "A frame already in DIR is kept only if it is a whole PNG (every CRC, IEND) made from the same\n"
    "scene text and loaded files, --param values, size, dpi, back end, geofig version and GL\n"
    "renderer; so a batch that was interrupted, even by kill -9, resumes where it stopped, and a\n"
    "changed setting renders again. Temporary files of killed runs are removed.\n"
    "SIGINT or SIGTERM stops every job; exit 0, 1 (bad input), 2 (environment), 128+signal.\n";

struct AnimateOptions {
  int first = 0, last = -1;  // -1: the last frame
  int shard = 0, shards = 1, jobs = 1;
  std::string video;
  bool pdf = false;  // --format pdf: one PDF, a page per frame
};

// Frame numbers are below base::kMaxFrames, so they fit an int once checked.
bool parse_range(const std::string& s, int& a, int& b) {
  const auto r = parse_whole_pair(s, ':');
  if (!r || r->first > r->second || r->second >= base::kMaxFrames) return false;
  a = int(r->first);
  b = int(r->second);
  return true;
}

bool parse_shard(const std::string& s, int& k, int& n) {
  const auto r = parse_whole_pair(s, '/');
  if (!r || r->second < 1 || r->first >= r->second || r->second > base::kMaxFrames) return false;
  k = int(r->first);
  n = int(r->second);
  return true;
}

std::string frame_name(const std::string& stem, int k) {
  char b[16];
  std::snprintf(b, sizeof b, "-%04d.png", k);
  return stem + b;
}

// Progress on stderr: a bar on a terminal, a line per tenth otherwise. Frames
// are counted from the writer's thread (once each file is in place) and
// skipped ones from the main thread, so it locks.
class Progress {
 public:
  explicit Progress(long total) : total_(total), tty_(isatty(fileno(stderr))), start_(std::chrono::steady_clock::now()) {}
  void frame_done() { count(true); }
  void frame_skipped() { count(false); }

 private:
  void count(bool rendered) {
    std::lock_guard lock(mutex_);
    ++done_;
    rendered_ += rendered ? 1 : 0;
    if (tty_) {
      const long width = 30, filled = total_ ? width * done_ / total_ : width;
      std::fprintf(stderr, "\r[%s%s] %s ", std::string(size_t(filled), '#').c_str(),
                   std::string(size_t(width - filled), ' ').c_str(), state().c_str());
      if (done_ == total_) std::fputc('\n', stderr);
    } else if (done_ == total_ || done_ % std::max(1L, total_ / 10) == 0) {
      std::fprintf(stderr, "%s\n", state().c_str());
    }
  }
  // "5/12 frames (3 present), 40.0 frames/s, 0.2 s left". A rate is measured
  // only on frames rendered: frames kept from an earlier run take no time, and
  // a run that kept every frame has no rate to report.
  std::string state() const {
    const long present = done_ - rendered_;
    if (done_ == total_ && rendered_ == 0) {
      return "all " + std::to_string(total_) + " frames present, nothing to render";
    }
    std::string line = std::to_string(done_) + "/" + std::to_string(total_) + " frames";
    if (present > 0) line += " (" + std::to_string(present) + " present)";
    if (rendered_ == 0) return line;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fps = double(rendered_) / std::max(s, 1e-9);
    char rate[64];
    std::snprintf(rate, sizeof rate, ", %.1f frames/s, %.1f s left", fps, double(total_ - done_) / fps);
    return line + rate;
  }
  std::mutex mutex_;
  long total_, done_ = 0, rendered_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

// The first frame of [first, ...] in shard `index` of `count` (k mod count == index).
int first_of_shard(int first, int index, int count) { return first + ((index - first % count) % count + count) % count; }

// What a frame's PNG records, so that a rerun keeps a frame only when it
// would render the same pixels: the scene's text and the files it loads, the
// frame, the --param overrides, the size, dpi and back end asked for, the
// geofig version and the GL renderer that drew it.
std::string resume_key(const scene::SceneDocument& doc, const std::vector<std::string>& loaded, const RenderOptions& o,
                       const render::ContextInfo& gl) {
  std::string key = "scene=" + doc.digest;
  for (const auto& f : loaded) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    key += " file=" + base::digest_of(bytes);
  }
  key += " params=";
  for (const auto& [name, value] : o.params) {
    char v[40];
    std::snprintf(v, sizeof v, "%.17g", value);
    key += name + "=" + v + ",";
  }
  char settings[64];
  std::snprintf(settings, sizeof settings, " dpi=%.17g backend=", o.dpi.value_or(0));
  key += " size=" + (!o.size ? std::string("0x0") : (o.size->height_from_content ? "width=" : "") + o.size->given);
  key += settings;
  key += render::to_string(o.backend);
  key += " version=" GEOFIG_VERSION " renderer=" + gl.renderer + "; " + gl.version;
  return key;
}

int run_jobs(const Options& given, const AnimateOptions& a) {
  // Each job is this command again, restricted to one shard of this shard,
  // started with an argument vector (no shell) and killed if this process dies.
  ChildProcesses children;
  for (int j = 0; j < a.jobs; ++j) {
    std::vector<std::string> argv{"geofig", "animate"};
    for (const auto& [name, value] : given.given) {
      if (name != "--jobs" && name != "--shard" && name != "--video") argv.push_back(name + "=" + value);
    }
    argv.push_back("--shard=" + std::to_string(a.shard + j * a.shards) + "/" + std::to_string(a.shards * a.jobs));
    argv.push_back("--");
    for (const auto& operand : given.operands) argv.push_back(operand);
    if (!children.start("/proc/self/exe", argv)) {
      std::fprintf(stderr, "geofig animate: error: cannot start job %d: %s\n", j, std::strerror(errno));
      return 2;
    }
  }
  const ChildOutcome o = children.wait_all();
  if (const int sig = ChildProcesses::interrupted()) {
    std::fprintf(stderr, "geofig animate: error: interrupted by signal %d; the jobs were stopped\n", sig);
    return 128 + sig;
  }
  if (!o.ok) {
    std::fprintf(stderr, "geofig animate: error: a job %s\n", o.how.c_str());
    return 2;
  }
  return 0;
}

// ffmpeg reads a name that starts with '-' as an option and one with a
// scheme as a URL: the frames are given as an absolute path, the video with
// ffmpeg's file: prefix, so every name is a file name.
std::string frame_pattern(const std::filesystem::path& dir, const std::string& stem) {
  return std::filesystem::absolute(dir / (stem + "-%04d.png")).string();
}

// Joins the frames first..last into a video with ffmpeg, after checking that
// every one of them is a whole PNG.
int write_video(const AnimateOptions& a, const RenderOptions& o, const std::string& stem, double fps, bool loop, int last) {
  for (int k = a.first; k <= last; ++k) {
    const auto f = o.out_dir / frame_name(stem, k);
    if (!render::check_png_file(f).whole) {
      std::fprintf(stderr, "geofig animate: error: --video needs every frame; %s is %s\n", f.string().c_str(),
                   std::filesystem::exists(f) ? "not a whole PNG" : "missing");
      return 1;
    }
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", fps);
  // ffmpeg writes a temporary file beside the video (with the video's
  // extension, by which ffmpeg picks the format), renamed over it once ffmpeg
  // succeeded: a failed or killed encoding leaves no partial video, and the
  // temporary file of a killed run is swept by the next.
  const std::filesystem::path video(a.video);
  render::remove_stale_temporary_files(folder_of(video));
  const std::filesystem::path tmp = render::temporary_path_keeping_extension(video);
  std::vector<std::string> argv{"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-start_number",
                                std::to_string(a.first), "-i", frame_pattern(o.out_dir, stem), "-frames:v",
                                std::to_string(last - a.first + 1)};
  for (std::string& arg : encoder_arguments(*video_format_of(video), loop)) argv.push_back(std::move(arg));
  argv.push_back("file:" + tmp.string());
  ChildOutcome r = run_program(argv);
  if (!r.ok) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "geofig animate: error: ffmpeg %s; %s was not written\n", r.how.c_str(), a.video.c_str());
    return 2;
  }
  if (std::rename(tmp.c_str(), video.c_str()) != 0) {
    const int why = errno;
    std::remove(tmp.c_str());
    std::fprintf(stderr, "geofig animate: error: cannot write %s: %s\n", a.video.c_str(), std::strerror(why));
    return 2;
  }
  std::printf("wrote %s\n", a.video.c_str());
  return 0;
}

// The frames of one shard, in order, each rendered unless a whole PNG with
// the same resume key is already there. Frames are visited one at a time: a
// batch of a million frames holds no list of them.
int render_frames(const scene::SceneDocument& doc, const AnimateOptions& a, const RenderOptions& o,
                  const std::filesystem::path& path, int last) {
  const std::string stem = path.stem().string();
  const int start = first_of_shard(a.first, a.shard, a.shards);
  const long total = start > last ? 0 : (last - start) / a.shards + 1;
  auto evaluate = [&](int k) {
    scene::Figure f = scene::evaluate_scene(doc, o.params, k);
    apply_overrides(f, o);
    return f;
  };
  try {
    base::ProfiledPhase fonts("fonts");
    const typeset::Typesetter typesetter;
    fonts.stop();
    base::ProfiledPhase gl("GL set-up in all");
    render::Renderer renderer(o.backend);
    gl.stop();
    std::string key;
    render::FrameWriter writer;
    Progress progress(total);
    for (int k = start; k <= last; k += a.shards) {
      std::optional<scene::Figure> f;
      try {
        // The key needs the files the scene loads: known once one frame is evaluated.
        if (key.empty()) {
          f = evaluate(k);
          key = resume_key(doc, f->loaded_files, o, renderer.info());
        }
        const auto done = render::check_png_file(o.out_dir / frame_name(stem, k));
        const auto it = done.text.find("geofig-frame");
        if (done.whole && it != done.text.end() && it->second == key + " frame=" + std::to_string(k)) {
          progress.frame_skipped();
          continue;
        }
        if (!f) f = evaluate(k);
      } catch (const scene::SceneError& e) {
        std::fprintf(stderr, "%s (frame %d)\n", e.formatted().c_str(), k);
        writer.finish();
        return 1;
      }
      const FrameTarget target{o.out_dir / frame_name(stem, k), scene::OutputFormat::png, {{"geofig-frame", key + " frame=" + std::to_string(k)}},
                               [&progress] { progress.frame_done(); }, " (frame " + std::to_string(k) + ")"};
      const Outcome outcome = render_figure(*f, {target}, renderer, typesetter, writer);
      if (outcome != Outcome::written) {
        writer.finish();
        return outcome == Outcome::bad_input ? 1 : 2;
      }
    }
    writer.finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geofig animate: error: %s\n", e.what());
    return 2;
  }
  return 0;
}

// animate's own options, after the shared render options.
std::vector<OptionSpec> animate_option_specs() {
  std::vector<OptionSpec> specs = render_option_specs();
  specs.push_back({"--frames", "", "A:B"});
  specs.push_back({"--shard", "", "K/N"});
  specs.push_back({"--jobs", "", "J"});
  specs.push_back({"--video", "", "FILE.mp4|.webm|.gif|.apng"});
  specs.push_back({"--format", "", "png|pdf"});
  return specs;
}

bool read_animate_options(const Options& given, AnimateOptions& a) {
  if (auto v = given.value("--frames"); v && !parse_range(*v, a.first, a.last)) {
    report_error("animate", "--frames " + *v + " is not A:B with 0 <= A <= B < " + std::to_string(base::kMaxFrames));
    return false;
  }
  if (auto v = given.value("--shard"); v && !parse_shard(*v, a.shard, a.shards)) {
    report_error("animate", "--shard " + *v + " is not K/N with 0 <= K < N <= " + std::to_string(base::kMaxFrames));
    return false;
  }
  if (auto v = given.value("--jobs")) {
    const auto jobs = parse_whole(*v);
    if (!jobs || *jobs < 1 || *jobs > base::kMaxJobs) {
      report_error("animate", "--jobs is a whole number from 1 to " + std::to_string(base::kMaxJobs));
      return false;
    }
    a.jobs = int(*jobs);
  }
  if (auto v = given.value("--format")) {
    if (*v != "png" && *v != "pdf") {
      report_error("animate", "--format " + *v + ": animate writes png (a file per frame) or pdf (one file, a page per frame)");
      return false;
    }
    a.pdf = *v == "pdf";
    if (a.pdf && (given.has("--shard") || given.has("--jobs") || given.has("--video"))) {
      report_error("animate", "--format pdf writes every frame into one file, so it takes no --shard, --jobs or --video");
      return false;
    }
  }
  if (auto v = given.value("--video")) {
    if (!video_format_of(*v)) {
      report_error("animate", "--video " + *v + ": the format is its extension, " + kVideoExtensions);
      return false;
    }
    a.video = *v;
  }
  return true;
}

}  // namespace

int animate_command(const Args& args) {
  Options given;
  RenderOptions o;
  if (auto done = start_rendering_command("animate", animate_option_specs(), args, kAnimateHelp, 1, 1, given, o)) return *done;
  AnimateOptions a;
  if (!read_animate_options(given, a)) return 1;
  if (o.size && o.size->height_from_content) {
    report_error("animate", "--width takes each frame's height from what it draws, so the frames would differ; give --size WxH");
    return 1;
  }
  const std::filesystem::path path(given.operands[0]);
  scene::SceneDocument doc;
  try {
    doc = scene::parse_scene(path.string());
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.formatted().c_str());
    return 1;
  }
  if (!doc.animation) {
    std::fprintf(stderr, "%s: error: the scene has no animate block (render it with geofig render)\n", path.string().c_str());
    return 1;
  }
  const int count = doc.animation->frame_count();  // at most base::kMaxFrames
  const int last = a.last < 0 ? count - 1 : a.last;
  if (last >= count) {
    std::fprintf(stderr, "geofig animate: error: --frames %d:%d goes past the scene's frames 0 to %d\n", a.first, a.last,
                 count - 1);
    return 1;
  }
  if (!a.video.empty() && !on_path("ffmpeg")) {
    std::fprintf(stderr, "geofig animate: error: --video needs ffmpeg, which is not installed (apt-get install ffmpeg)\n");
    return 2;
  }
  if (!prepare_output_directory("animate", o.out_dir)) return 2;
  if (a.pdf) return write_animation_pdf(doc, o, path, a.first, last);
  // In this process only: --jobs leaves the rendering to its children.
  if (a.jobs <= 1) render::start_loading_gl_library(o.backend);
  const std::string stem = path.stem().string();
  const int status = a.jobs > 1 ? run_jobs(given, a) : render_frames(doc, a, o, path, last);
  if (status == 0 && !a.video.empty()) return write_video(a, o, stem, doc.animation->fps, doc.animation->loop, last);
  return status;
}

}  // namespace geofig::cli
