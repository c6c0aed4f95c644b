// Where the commands that write figures put them: what an output path names
// (a file in one of the formats, or a directory) and the directory made ready
// for writing. Every writing command — render, watch, animate, check's report,
// sheet — goes through prepare_output_directory, so each folder it writes into
// is created with one message on failure, and swept of the temporary files a
// killed geofig left there (render/atomic_file.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/output_format.h"

namespace geofig::cli {

// The format a file name's extension names (any case), or nullopt.
std::optional<scene::OutputFormat> format_of_file(const std::filesystem::path& p);

// True, after printing `geofig COMMAND: error: -o PATH: unknown output format
// '.jpg' (png, pdf or svg)` and `hint`, when `p` ends in an extension that is
// no output format: writing a PNG under that name, or making it a directory,
// would leave a file that is not what its name says.
bool refuse_unknown_format(const std::string& command, const std::filesystem::path& p, const std::string& hint = "");

// Creates `dir` (and its parents) and removes the temporary files that dead
// processes of this host left in it. False, after printing `geofig COMMAND:
// error: cannot create the output directory DIR: why`, when it cannot.
bool prepare_output_directory(const std::string& command, const std::filesystem::path& dir);

// The folder a file named on the command line is written into ("." for a bare name).
std::filesystem::path folder_of(const std::filesystem::path& file);

}  // namespace geofig::cli
