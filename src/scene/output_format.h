// The files a figure is written as: a PNG at its dpi, or a vector PDF or SVG
// (vector/), or pdf_tex: the PDF without its labels (FIG.pdf) and the LaTeX
// that sets them over it (FIG.pdf_tex). The word names the format in a scene,
// on the command line and as the file's extension.
#pragma once

#include <optional>
#include <string>

namespace geofig::scene {

enum class OutputFormat { png, pdf, svg, pdf_tex };

inline const char* format_name(OutputFormat f) {
  switch (f) {
    case OutputFormat::png: return "png";
    case OutputFormat::pdf: return "pdf";
    case OutputFormat::svg: return "svg";
    case OutputFormat::pdf_tex: return "pdf_tex";
  }
  return "png";
}

// The format of a word (any case), or nullopt.
inline std::optional<OutputFormat> format_named(std::string word) {
  for (char& c : word) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  for (const OutputFormat f : {OutputFormat::png, OutputFormat::pdf, OutputFormat::svg, OutputFormat::pdf_tex}) {
    if (word == format_name(f)) return f;
  }
  return std::nullopt;
}

inline constexpr const char* kFormatWords = "png, pdf, svg or pdf_tex";

// figure: {surfaces: auto | image | vector}: how a PDF or SVG draws its flat,
// one-coloured surfaces (draw::VectorSurfaces).
enum class VectorSurfaces { automatic, images, fills };  // the words auto, image, vector

}  // namespace geofig::scene
