// Compiling a LaTeX document from a test as its author does, and reading what
// TeX says about it: which tools are installed, whether pdflatex compiled the
// document, and the boxes its log reports as overfull.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include "run_geofig.h"

namespace geofig_cli_test {

// Whether every program named (a shell word list: "pdflatex pdftocairo") is on the PATH.
inline bool have(const std::string& tools) {
  return std::system(("command -v " + tools + " >/dev/null 2>&1").c_str()) == 0;
}

// Whether the TeX installation has a file (a class, a package: "beamer.cls").
inline bool tex_has(const std::string& file) {
  return std::system(("kpsewhich " + file + " >/dev/null 2>&1").c_str()) == 0;
}

// pdflatex on `name` in `dir`, stopping at the first error; `console` gets what
// it printed. The log is `dir`/<name less .tex>.log.
inline bool pdflatex(const fs::path& dir, const std::string& name, std::string& console) {
  const std::string cmd = "cd " + dir.string() + " && pdflatex -interaction=nonstopmode -halt-on-error " + name +
                          " >" + name + ".out 2>&1";
  const bool ok = std::system(cmd.c_str()) == 0;
  console = bytes(dir / (name + ".out"));
  return ok;
}

// The lines of a TeX log that report an overfull box, horizontal ("Overfull
// \hbox (94.1pt too wide) in paragraph at lines 5--5": wider than the line)
// or vertical ("Overfull \vbox (18.0pt too high)": higher than the page or
// frame), each with the line after it, which says what was in the box.
inline std::vector<std::string> overfull_boxes(const std::string& log) {
  std::vector<std::string> out;
  for (size_t at = log.find("Overfull \\"); at != std::string::npos; at = log.find("Overfull \\", at + 1)) {
    const size_t first = log.find('\n', at);
    const size_t second = first == std::string::npos ? first : log.find('\n', first + 1);
    out.push_back(log.substr(at, second == std::string::npos ? std::string::npos : second - at));
  }
  return out;
}

}  // namespace geofig_cli_test
