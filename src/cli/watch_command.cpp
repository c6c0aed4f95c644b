#include <sys/inotify.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <set>

#include "cli/commands.h"
#include "cli/scene_render.h"

namespace geofig::cli {

namespace {

constexpr const char* kHelp =
    "usage: geofig watch FILE [-o|--output DIR] [--size WxH] [--dpi N] [--backend osmesa|egl] [--param NAME=VALUE]...\n"
    "\n"
    "Renders the scene, then again whenever it or a file it loads (a mesh, a CSV) is saved, printing\n"
    "diagnostics without exiting; a change of permissions (chmod) counts as a save. Every file a\n"
    "render loaded stays watched after a failed one. Stop it with Ctrl-C.\n";

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM: the only way to leave the loop

}  // namespace

int watch_command(const Args& args) {
  Options given;
  if (const auto r = parse_options("watch", render_option_specs(), args, kHelp, given); r != ParseResult::ok) {
    return exit_status(r);
  }
  RenderOptions o;
  if (!read_render_options("watch", given, o)) return 1;
  if (given.operands.size() != 1) {
    report_error("watch", "watch takes one scene file (geofig watch --help)");
    return 1;
  }
  const std::filesystem::path scene(given.operands[0]);
  if (!std::filesystem::is_regular_file(scene)) {
    std::fprintf(stderr, "%s: error: no such scene file\n", scene.string().c_str());
    return 1;
  }
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  try {
    std::filesystem::create_directories(o.out_dir);
    const typeset::Typesetter typesetter;
    render::Renderer renderer(o.backend);
    const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd < 0) throw std::runtime_error("inotify is not available");
    // Every file any render loaded stays watched: a render that fails before
    // it reaches a mesh (the mesh missing, unreadable, broken) must still wake
    // up when that mesh is mended.
    std::set<std::string> names{std::filesystem::absolute(scene).lexically_normal().string()};
    for (;;) {
      std::vector<std::string> loaded;
      try {
        render::FrameWriter writer;
        render_scene(scene, o, renderer, typesetter, writer, &loaded);
        writer.finish();
      } catch (const render::RenderError& e) {  // an unwritable output: say so, and keep watching
        std::fprintf(stderr, "geofig watch: error: %s\n", e.what());
      }
      std::fflush(stdout);
      std::fflush(stderr);
      // Editors save by writing in place or by renaming a new file over the
      // old one, so watch the folders and match the names.
      for (const auto& f : loaded) names.insert(std::filesystem::absolute(f).lexically_normal().string());
      std::set<std::string> dirs;
      for (const auto& n : names) dirs.insert(std::filesystem::path(n).parent_path().string());
      std::vector<int> watches;
      std::vector<std::string> watch_dirs;
      for (const auto& d : dirs) {
        watches.push_back(inotify_add_watch(fd, d.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_ATTRIB));
        watch_dirs.push_back(d);
      }
      bool changed = false;
      while (!changed && !g_stop) {
        alignas(inotify_event) char buf[4096];
        const ssize_t n = read(fd, buf, sizeof buf);
        if (n <= 0) {
          usleep(100'000);
          continue;
        }
        for (ssize_t i = 0; i < n;) {
          const auto* ev = reinterpret_cast<const inotify_event*>(buf + i);
          for (size_t w = 0; w < watches.size(); ++w) {
            if (watches[w] == ev->wd && ev->len &&
                names.count((std::filesystem::path(watch_dirs[w]) / ev->name).lexically_normal().string())) {
              changed = true;
            }
          }
          i += ssize_t(sizeof(inotify_event) + ev->len);
        }
      }
      for (int w : watches) inotify_rm_watch(fd, w);
      if (g_stop) break;
      usleep(50'000);  // let the editor finish writing
    }
    close(fd);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geofig: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace geofig::cli
