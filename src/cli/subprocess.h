// Other programs started by geofig — ffmpeg for --video, geofig itself for the
// processes of `animate --jobs` — always with an argument vector, never through
// a shell, so no file name is ever parsed as shell syntax.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace geofig::cli {

// Whether `program` is an executable file in a directory of $PATH.
bool on_path(const std::string& program);

// How a child ended, in words for a message ("exited with status 1",
// "was killed by signal 9"), and whether it succeeded.
struct ChildOutcome {
  bool ok = false;
  std::string how;
};

// Runs argv[0] (looked up in $PATH) with these arguments and waits for it.
ChildOutcome run_program(const std::vector<std::string>& argv);

// The processes of one command: each started with an argument vector, and each
// killed by the kernel when this process dies (PR_SET_PDEATHSIG), however it
// dies. SIGINT and SIGTERM to this process are passed on to them.
class ChildProcesses {
 public:
  ChildProcesses();
  ~ChildProcesses();  // kills and reaps those still running
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;

  // Starts `path` (an absolute path, not looked up) with argv; false if it could not.
  bool start(const std::string& path, const std::vector<std::string>& argv);

  // Waits for every child; the first failure, or ok.
  ChildOutcome wait_all();

  // The signal that stopped this process's wait (SIGINT, SIGTERM), or 0.
  static int interrupted();

 private:
  std::vector<pid_t> pids_;
};

}  // namespace geofig::cli
