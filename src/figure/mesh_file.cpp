#include "figure/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "base/limits.h"
#include "base/sanitizers.h"

namespace geofig::figure {

using namespace geofig::draw;  // this module builds DrawLists: their types unqualified

namespace {

// Reads the file with assimp, in this process.
Mesh read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  Mesh out;
  size_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    triangles += m->mNumFaces;
    if (triangles > base::kMaxMeshTriangles) {
      throw std::runtime_error("mesh " + path + " has more than the limit of " +
                               std::to_string(base::kMaxMeshTriangles) + " triangles");
    }
    const uint32_t base = uint32_t(out.positions.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out.positions.emplace_back(p.x, p.y, p.z);
      // A file's own normals are kept (smooth where its author made them
      // smooth); without them faces are shaded flat, so edges stay sharp.
      if (m->mNormals) out.normals.emplace_back(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        const unsigned idx = m->mFaces[f].mIndices[k];
        if (idx >= m->mNumVertices) throw std::runtime_error("mesh " + path + " has a face with a vertex it does not have");
        out.indices.push_back(base + idx);
      }
    }
  }
  if (out.normals.size() != out.positions.size()) out.normals.clear();
  if (out.indices.empty()) throw std::runtime_error("mesh " + path + " has no triangles");
  for (const auto& p : out.positions) {
    if (!p.allFinite()) throw std::runtime_error("mesh " + path + " has a NaN or infinite vertex");
  }
  for (const auto& n : out.normals) {
    if (!n.allFinite()) throw std::runtime_error("mesh " + path + " has a NaN or infinite normal");
  }
  return out;
}

// The child's answer on the pipe: a status byte, then an error message or the
// mesh's three arrays, each as a count and its bytes.
// Moves n bytes with `io` (read or write on a pipe), through short transfers
// and interruptions; false when the other end closed or failed.
template <class Byte, class Io>
bool transfer_all(Io io, int fd, Byte* p, size_t n) {
  while (n > 0) {
    const ssize_t k = io(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= size_t(k);
  }
  return true;
}

bool write_all(int fd, const void* data, size_t n) { return transfer_all(::write, fd, static_cast<const char*>(data), n); }
bool read_all(int fd, void* data, size_t n) { return transfer_all(::read, fd, static_cast<char*>(data), n); }

template <class T>
bool write_array(int fd, const std::vector<T>& v) {
  const uint64_t n = v.size();
  return write_all(fd, &n, sizeof n) && write_all(fd, v.data(), n * sizeof(T));
}

template <class T>
bool read_array(int fd, std::vector<T>& v, uint64_t most) {
  uint64_t n = 0;
  if (!read_all(fd, &n, sizeof n) || n > most) return false;
  v.resize(size_t(n));
  return read_all(fd, v.data(), size_t(n) * sizeof(T));
}

[[noreturn]] void answer_in_child(int fd, const std::string& path) {
  // The child's own limits: assimp may not take more than these, whatever the file.
  if (!base::kAddressSanitizer) {
    const rlimit memory{base::kMaxMeshReaderBytes, base::kMaxMeshReaderBytes};
    setrlimit(RLIMIT_AS, &memory);
  }
  alarm(base::kMaxMeshReaderSeconds);
  // A crash here is assimp's, and the parent reports it: no handler of this
  // process's (a sanitizer's, a fuzzer's) should treat it as its own.
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
  // assimp's own assertion messages would read as geofig's; the parent says what failed.
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) dup2(null, STDERR_FILENO);
  try {
    const Mesh m = read_with_assimp(path);
    const uint8_t ok = 1;
    const bool sent = write_all(fd, &ok, 1) && write_array(fd, m.positions) && write_array(fd, m.normals) &&
                      write_array(fd, m.indices);
    _exit(sent ? 0 : 3);
  } catch (const std::bad_alloc&) {
    const uint8_t no = 0;
    const std::string why = "cannot read mesh " + path + ": reading it needs more than " +
                            std::to_string(base::kMaxMeshReaderBytes >> 30) + " GiB";
    write_all(fd, &no, 1) && write_array(fd, std::vector<char>(why.begin(), why.end()));
    _exit(0);
  } catch (const std::exception& e) {
    const uint8_t no = 0;
    const std::string why = e.what();
    write_all(fd, &no, 1) && write_array(fd, std::vector<char>(why.begin(), why.end()));
    _exit(0);
  }
}

}  // namespace

Mesh load_mesh_file(const std::string& path) {
  // Before assimp reads it: assimp holds the whole file, and its parse, in memory.
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read mesh " + path + ": " + ec.message());
  if (bytes > base::kMaxMeshFileBytes) {
    throw std::runtime_error("mesh " + path + " is larger than the limit of " +
                             std::to_string(base::kMaxMeshFileBytes >> 20) + " MiB");
  }
  // assimp asserts (aborts) on some malformed files and has no bound on its
  // memory or time, so it reads in a child process with limits of its own: a
  // file that crashes it, or exhausts it, is an error here, not a crash.
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("cannot read mesh ") + path + ": " + std::strerror(errno));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("cannot read mesh ") + path + ": " + std::strerror(errno));
  }
  if (pid == 0) {
    close(fds[0]);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(2);
    answer_in_child(fds[1], path);
  }
  close(fds[1]);
  uint8_t ok = 0;
  Mesh out;
  std::vector<char> message;
  const uint64_t most_vertices = 3 * uint64_t(base::kMaxMeshTriangles);
  const bool got = read_all(fds[0], &ok, 1) &&
                   (ok ? read_array(fds[0], out.positions, most_vertices) && read_array(fds[0], out.normals, most_vertices) &&
                             read_array(fds[0], out.indices, most_vertices)
                       : read_array(fds[0], message, 1u << 20));
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got && !ok) throw std::runtime_error(std::string(message.begin(), message.end()));
  if (got && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    for (uint32_t i : out.indices) {
      if (i >= out.positions.size()) throw std::runtime_error("cannot read mesh " + path + ": a face with no vertex");
    }
    return out;
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
    throw std::runtime_error("cannot read mesh " + path + ": reading it took longer than the limit of " +
                             std::to_string(base::kMaxMeshReaderSeconds) + " s");
  }
  throw std::runtime_error("cannot read mesh " + path + ": the mesh reader (assimp) failed on it (" +
                           (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                                : "status " + std::to_string(WEXITSTATUS(status))) +
                           ")");
}

}  // namespace geofig::figure
