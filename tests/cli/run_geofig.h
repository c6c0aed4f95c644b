// Running the geofig executable from a test as a user runs it: exit status,
// standard output and error, each call with files of its own.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace geofig_cli_test {

namespace fs = std::filesystem;

struct Outcome {
  int status;  // the exit status; -1 when killed by a signal
  std::string out, err;
};

inline std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Runs geofig as a maintainer at a workstation does. The tests' own environment
// may be a CI runner (CI=true), where `geofig accept` rightly refuses; the child
// must not inherit that, or a test that makes its golden the user's way cannot.
// A test that wants CI's behaviour passes it in `env`.
inline Outcome geofig(const std::string& args, const std::string& env = "env -u CI") {
  // ctest runs these tests in parallel processes: every call has files of its own.
  static int calls = 0;
  const fs::path dir = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "cli" / "runs";
  fs::create_directories(dir);
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(++calls);
  const fs::path out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string cmd = env + " " + std::string(GEOFIG_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int s = std::system(cmd.c_str());
  return Outcome{WIFEXITED(s) ? WEXITSTATUS(s) : -1, bytes(out), bytes(err)};
}

// What a shell command prints on standard output (a tool's report: pdfinfo, ffprobe).
inline std::string command_output(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  pclose(p);
  return out;
}

inline fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The PNG files of a folder, by name.
inline std::vector<std::string> pngs(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Files of a folder whose name holds ".tmp-": temporary files left behind.
inline std::vector<std::string> temporary_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().filename().string());
  }
  return out;
}

inline std::uint32_t be32(const std::string& b, size_t at) {
  return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

// The PNG's size in pixels (IHDR) and its pixels per metre (pHYs, unit 1).
struct PngSize {
  std::uint32_t width = 0, height = 0, per_metre_x = 0, per_metre_y = 0;
};
inline PngSize png_size(const fs::path& png) {
  const std::string b = bytes(png);
  PngSize s;
  for (size_t at = 8; at + 8 <= b.size();) {
    const std::uint32_t n = be32(b, at);
    const std::string type = b.substr(at + 4, 4);
    if (type == "IHDR") s.width = be32(b, at + 8), s.height = be32(b, at + 12);
    if (type == "pHYs" && b[at + 16] == 1) s.per_metre_x = be32(b, at + 8), s.per_metre_y = be32(b, at + 12);
    at += 12 + size_t(n);
  }
  return s;
}

// The page sizes pdfinfo reports for each page ("108 x 90 pts"), in order.
inline std::vector<std::string> page_sizes(const fs::path& pdf) {
  const std::string info = command_output("pdfinfo -f 1 -l 9999 " + pdf.string());
  std::vector<std::string> out;
  for (size_t at = info.find("Page "); at != std::string::npos; at = info.find("Page ", at + 1)) {
    const size_t colon = info.find("size:", at), end = info.find('\n', at);
    if (colon < end) out.push_back(info.substr(info.find_first_not_of(' ', colon + 5), end - info.find_first_not_of(' ', colon + 5)));
  }
  return out;
}

// How many of the PDF's pages differ from every other one: each rasterized
// (pdftocairo, at `dpi`) into a folder of its own beside it.
inline size_t distinct_pages(const fs::path& pdf, int dpi) {
  const fs::path dir = pdf.parent_path() / (pdf.stem().string() + "-pages");
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (std::system(("pdftocairo -png -r " + std::to_string(dpi) + " " + pdf.string() + " " + (dir / "page").string()).c_str()) != 0) return 0;
  std::vector<std::string> rasters;
  for (const auto& p : pngs(dir)) rasters.push_back(bytes(dir / p));
  std::sort(rasters.begin(), rasters.end());
  return size_t(std::unique(rasters.begin(), rasters.end()) - rasters.begin());
}

}  // namespace geofig_cli_test
