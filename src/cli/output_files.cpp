#include "cli/output_files.h"

#include "cli/options.h"
#include "render/atomic_file.h"

namespace geofig::cli {

std::optional<scene::OutputFormat> format_of_file(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  if (ext.size() < 2) return std::nullopt;
  return scene::format_named(ext.substr(1));
}

bool refuse_unknown_format(const std::string& command, const std::filesystem::path& p, const std::string& hint) {
  const std::string ext = p.extension().string();
  if (ext.empty() || format_of_file(p)) return false;
  report_error(command, "-o " + p.string() + ": unknown output format '" + ext + "' (" + scene::kFormatWords + ")" + hint);
  return true;
}

bool prepare_output_directory(const std::string& command, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    report_error(command, "cannot create the output directory " + dir.string() + ": " + ec.message());
    return false;
  }
  render::remove_stale_temporary_files(dir);
  return true;
}

std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

}  // namespace geofig::cli
