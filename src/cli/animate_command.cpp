#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.h"
#include "cli/scene_render.h"
#include "draw/figure_drawlist.h"
#include "render/png.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {

constexpr const char* kHelp =
    "usage: geofig animate SCENE -o DIR [--frames A:B] [--shard K/N] [--jobs J] [--video FILE.mp4]\n"
    "                      [--size WxH] [--dpi N] [--backend osmesa|egl]\n"
    "\n"
    "Renders the frames of the scene's `animate:` block into DIR/<stem>-0000.png…, in one process\n"
    "with one GL context, encoding PNGs on a second thread.\n"
    "  --frames A:B   only frames A to B (0-based, inclusive)\n"
    "  --shard K/N    only the frames k with k mod N = K (0 <= K < N): N machines split a batch\n"
    "                 with no coordination (a Slurm array task, a Kubernetes indexed Job...)\n"
    "  --jobs J       J processes on this machine, each a shard\n"
    "  --video FILE   then joins all the frames into a video with ffmpeg (when it is installed)\n"
    "Frames already written whole for the same scene and settings are skipped, so a batch that\n"
    "was interrupted resumes where it stopped.\n";

struct AnimateOptions {
  int first = 0, last = -1;  // -1: the last frame
  int shard = 0, shards = 1, jobs = 1;
  std::string video;
};

bool parse_range(const std::string& s, int& a, int& b) {
  return std::sscanf(s.c_str(), "%d:%d", &a, &b) == 2 && a >= 0 && b >= a;
}

std::string frame_name(const std::string& stem, int k) {
  char b[16];
  std::snprintf(b, sizeof b, "-%04d.png", k);
  return stem + b;
}

class Progress {
 public:
  Progress(int total) : total_(total), tty_(isatty(fileno(stderr))), start_(std::chrono::steady_clock::now()) {}
  void frame_done() {
    ++done_;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fps = done_ / std::max(s, 1e-9);
    const double left = (total_ - done_) / std::max(fps, 1e-9);
    if (tty_) {
      const int width = 30, filled = total_ ? width * done_ / total_ : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d frames, %.1f frames/s, %.1f s left ", std::string(size_t(filled), '#').c_str(),
                   std::string(size_t(width - filled), ' ').c_str(), done_, total_, fps, left);
      if (done_ == total_) std::fputc('\n', stderr);
    } else if (done_ == total_ || done_ % std::max(1, total_ / 10) == 0) {
      std::fprintf(stderr, "%d/%d frames, %.1f frames/s, %.1f s left\n", done_, total_, fps, left);
    }
  }

 private:
  int total_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

int run_jobs(const Args& args, const AnimateOptions& a) {
  // Each job is this command again, restricted to one shard of this shard.
  std::vector<pid_t> children;
  for (int j = 0; j < a.jobs; ++j) {
    Args child{"animate"};
    for (size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--jobs" || args[i] == "--shard" || args[i] == "--video") { ++i; continue; }
      child.push_back(args[i]);
    }
    child.push_back("--shard");
    child.push_back(std::to_string(a.shard + j * a.shards) + "/" + std::to_string(a.shards * a.jobs));
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<char*> argv{const_cast<char*>("geofig")};
      for (auto& s : child) argv.push_back(s.data());
      argv.push_back(nullptr);
      execv("/proc/self/exe", argv.data());
      _exit(2);
    }
    if (pid < 0) {
      std::fprintf(stderr, "geofig animate: error: cannot start job %d\n", j);
      return 2;
    }
    children.push_back(pid);
  }
  int status = 0;
  for (pid_t p : children) {
    int s = 0;
    waitpid(p, &s, 0);
    status = std::max(status, WIFEXITED(s) ? WEXITSTATUS(s) : 2);
  }
  return status;
}

}  // namespace

int animate_command(const Args& args) {
  AnimateOptions a;
  Args rest;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    const bool has = i + 1 < args.size();
    if (s == "--help" || s == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (s == "--frames" && has) {
      if (!parse_range(args[++i], a.first, a.last)) {
        std::fprintf(stderr, "geofig animate: error: --frames %s is not A:B with 0 <= A <= B\n", args[i].c_str());
        return 1;
      }
    } else if (s == "--shard" && has) {
      if (std::sscanf(args[++i].c_str(), "%d/%d", &a.shard, &a.shards) != 2 || a.shards < 1 || a.shard < 0 ||
          a.shard >= a.shards) {
        std::fprintf(stderr, "geofig animate: error: --shard %s is not K/N with 0 <= K < N\n", args[i].c_str());
        return 1;
      }
    } else if (s == "--jobs" && has) {
      a.jobs = std::atoi(args[++i].c_str());
      if (a.jobs < 1 || a.jobs > 64) {
        std::fprintf(stderr, "geofig animate: error: --jobs is between 1 and 64\n");
        return 1;
      }
    } else if (s == "--video" && has) {
      a.video = args[++i];
    } else {
      rest.push_back(s);
    }
  }
  RenderOptions o;
  std::vector<std::string> inputs;
  if (!parse_render_options(rest, o, inputs, kHelp)) return 1;
  if (inputs.size() != 1) {
    std::fputs(kHelp, stderr);
    return 1;
  }
  const std::filesystem::path path(inputs[0]);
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
  const int count = doc.animation->frame_count();
  const int last = a.last < 0 ? count - 1 : std::min(a.last, count - 1);
  if (a.first > last) {
    std::fprintf(stderr, "geofig animate: error: the scene has frames 0 to %d\n", count - 1);
    return 1;
  }
  if (!a.video.empty() && std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "geofig animate: error: --video needs ffmpeg, which is not installed (apt-get install ffmpeg)\n");
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: error: cannot create the output directory: %s\n", o.out_dir.string().c_str(), ec.message().c_str());
    return 2;
  }
  int status = 0;
  if (a.jobs > 1) {
    status = run_jobs(args, a);
  } else {
    // What a frame's PNG records, so a rerun knows which frames are done.
    char settings[128];
    std::snprintf(settings, sizeof settings, "%dx%d@%g:%s", o.size ? o.size->first : 0, o.size ? o.size->second : 0,
                  o.dpi.value_or(0), render::to_string(o.backend));
    const std::string key = doc.digest + ":" + settings;
    const std::string stem = path.stem().string();
    std::vector<int> todo;
    for (int k : scene::shard_frames(a.first, last, a.shard, a.shards)) {
      const auto out = o.out_dir / frame_name(stem, k);
      const auto text = render::read_png_text(out);
      auto it = text.find("geofig-frame");
      if (it != text.end() && it->second == key + ":" + std::to_string(k)) continue;  // written whole before
      todo.push_back(k);
    }
    try {
      const typeset::Typesetter typesetter;
      render::Renderer renderer(o.backend);
      render::FrameWriter writer;
      Progress progress(int(todo.size()));
      for (int k : todo) {
        draw::DrawList list;
        try {
          scene::Figure f = scene::evaluate_scene(doc, o.params, k);
          apply_overrides(f, o);
          list = draw::figure_to_drawlist(f, typesetter);
        } catch (const scene::SceneError& e) {
          std::fprintf(stderr, "%s (frame %d)\n", e.formatted().c_str(), k);
          writer.finish();
          return 1;
        }
        if (auto why = render::check_limits(list, renderer.settings())) {
          std::fprintf(stderr, "%s: error: %s\n", path.string().c_str(), why->c_str());
          return 1;
        }
        writer.submit(o.out_dir / frame_name(stem, k), renderer.render(list).image, list.dpi,
                      {{"geofig-frame", key + ":" + std::to_string(k)}});
        progress.frame_done();
      }
      writer.finish();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "geofig animate: error: %s\n", e.what());
      return 2;
    }
  }
  if (status == 0 && !a.video.empty()) {
    const std::string stem = path.stem().string();
    for (int k = a.first; k <= last; ++k) {
      if (!std::filesystem::exists(o.out_dir / frame_name(stem, k))) {
        std::fprintf(stderr, "geofig animate: error: --video needs every frame; %s is missing\n", frame_name(stem, k).c_str());
        return 1;
      }
    }
    const std::string cmd = "ffmpeg -y -loglevel error -framerate " + std::to_string(doc.animation->fps) + " -start_number " +
                            std::to_string(a.first) + " -i '" + (o.out_dir / (stem + "-%04d.png")).string() +
                            "' -frames:v " + std::to_string(last - a.first + 1) +
                            " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p '" + a.video + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "geofig animate: error: ffmpeg failed to write %s\n", a.video.c_str());
      return 2;
    }
    std::printf("wrote %s\n", a.video.c_str());
  }
  return status;
}

}  // namespace geofig::cli
