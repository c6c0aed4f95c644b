// Files written so that no reader, and no fault, ever sees half of one: the
// bytes go to a temporary file beside the target, which is renamed over it
// only once complete. A failed write (disk full, a read-only folder) removes
// its temporary file and leaves the old file as it was; a process killed
// mid-write leaves a temporary file named for its host and process, which the
// next writer into that folder removes once that process is gone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>

#include "render/context.h"

namespace geofig::render {

// A file that could not be written (a full disk, a read-only folder): the
// command's environment failure, not the scene's.
class WriteError : public RenderError {
 public:
  using RenderError::RenderError;
};

// "<path>.tmp-<host>-<pid>": this process's temporary file for `path`.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);
// The same with the extension of `path` again at the end ("v.mp4.tmp-<host>-<pid>.mp4"),
// for a program that picks the format by the extension (ffmpeg).
std::filesystem::path temporary_path_keeping_extension(const std::filesystem::path& path);

// Writes bytes to path atomically; throws WriteError when it cannot.
// `before_rename` runs when the temporary file is complete (a test's fault
// injection point: GEOFIG_FAULT, see frame_writer.h).
void write_file_atomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes,
                           const std::function<void()>& before_rename = {});

// Writes several files as one: each to its temporary file, and only once all
// are complete is any renamed over its target (a file that refers to another,
// as a LaTeX overlay to its PDF). A failed write removes every temporary file
// and leaves all the targets as they were. Throws WriteError.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::vector<uint8_t>>>& files,
                            const std::function<void()>& before_rename = {});

// Removes the temporary files in `dir` (of either kind above) left by
// processes of this host that no longer run (killed with SIGKILL, say);
// returns how many it removed. Those of live processes, and of other hosts
// sharing the folder, are left alone.
int remove_stale_temporary_files(const std::filesystem::path& dir);

}  // namespace geofig::render
