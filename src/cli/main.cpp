// geofig — figures of robotics geometry, headless, into PNG files.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: geofig <command> [options]\n"
    "\n"
    "commands:\n"
    "  render FILE_OR_DIR... [-o DIR]   render scenes into DIR (default figures/)\n"
    "  --help                           this text\n"
    "  --version                        print the version\n";

int render(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> scenes;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o") { ++i; continue; }
    std::filesystem::path p(args[i]);
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".yaml") scenes.push_back(e.path());
      }
    } else if (std::filesystem::exists(p, ec)) {
      scenes.push_back(p);
    } else {
      std::fprintf(stderr, "%s: error: no such file or directory\n", args[i].c_str());
      return 1;
    }
  }
  std::printf("geofig render: found %zu scene(s); the scene language is not built yet, rendered 0 figures\n",
              scenes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") { std::puts("geofig 0.1.0"); return 0; }
  if (args[0] == "render") return render({args.begin() + 1, args.end()});
  std::fprintf(stderr, "geofig: error: unknown command '%s'\n%s", args[0].c_str(), kUsage);
  return 1;
}
