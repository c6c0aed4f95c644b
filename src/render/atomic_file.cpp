#include "render/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace geofig::render {

namespace {

const std::string& host_name() {
  static const std::string name = [] {
    char b[256] = {};
    if (gethostname(b, sizeof b - 1) != 0 || !b[0]) return std::string("localhost");
    std::string s(b);
    for (char& c : s) {
      if (c == '/' || c == '\\') c = '_';
    }
    return s;
  }();
  return name;
}

const std::string kMarker = ".tmp-";

}  // namespace

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  return path.string() + kMarker + host_name() + "-" + std::to_string(::getpid());
}

std::filesystem::path temporary_path_keeping_extension(const std::filesystem::path& path) {
  return temporary_path_for(path).string() + path.extension().string();
}

namespace {

// The bytes in path's temporary file, complete; throws WriteError (and leaves no temporary file) when it cannot.
std::filesystem::path write_temporary(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  const std::filesystem::path tmp = temporary_path_for(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw WriteError("cannot write " + path.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int write_error = errno;
  // fclose flushes the last buffer: on a full disk it is often here that the write fails.
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    const int err = written ? errno : write_error;
    std::remove(tmp.c_str());
    throw WriteError("cannot write " + path.string() + ": " + std::strerror(err));
  }
  return tmp;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes,
                           const std::function<void()>& before_rename) {
  write_files_atomically({{path, bytes}}, before_rename);
}

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::vector<uint8_t>>>& files,
                            const std::function<void()>& before_rename) {
  std::vector<std::filesystem::path> temporaries;
  const auto remove_temporaries = [&] {
    for (const auto& t : temporaries) std::remove(t.c_str());
  };
  try {
    for (const auto& [path, bytes] : files) temporaries.push_back(write_temporary(path, bytes));
    if (before_rename) before_rename();
  } catch (...) {
    remove_temporaries();
    throw;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
      const int err = errno;
      remove_temporaries();
      throw WriteError("cannot write " + files[i].first.string() + ": " + std::strerror(err));
    }
    temporaries[i].clear();
  }
}

int remove_stale_temporary_files(const std::filesystem::path& dir) {
  const std::string mine = kMarker + host_name() + "-";
  int removed = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(mine);
    if (at == std::string::npos) continue;
    const char* digits = name.c_str() + at + mine.size();
    const char* end = name.c_str() + name.size();
    long pid = 0;
    const auto [stop, err] = std::from_chars(digits, end, pid);
    // The pid ends the name, or an extension kept after it does (temporary_path_keeping_extension).
    const bool extension_only = stop != end && *stop == '.' && std::string_view(stop + 1, end).find('.') == std::string_view::npos;
    if (err != std::errc() || (stop != end && !extension_only) || pid <= 0) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (pid == ::getpid() || kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    if (std::filesystem::remove(e.path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace geofig::render
