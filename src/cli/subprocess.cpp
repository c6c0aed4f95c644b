#include "cli/subprocess.h"

#include <spawn.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>

extern char** environ;

namespace geofig::cli {

namespace {

std::vector<char*> c_argv(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const auto& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

ChildOutcome outcome_of(int status) {
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    return {code == 0, "exited with status " + std::to_string(code)};
  }
  if (WIFSIGNALED(status)) return {false, "was killed by signal " + std::to_string(WTERMSIG(status))};
  return {false, "ended abnormally"};
}

ChildOutcome wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return {false, std::string("could not be waited for: ") + std::strerror(errno)};
  }
  return outcome_of(status);
}

// The children of the one ChildProcesses alive, for the signal handler. A
// fixed array: the handler may only touch async-signal-safe state.
constexpr int kMaxChildren = 256;
pid_t g_children[kMaxChildren];
volatile std::sig_atomic_t g_child_count = 0;
volatile std::sig_atomic_t g_interrupted = 0;

void pass_on(int signal) {
  g_interrupted = signal;
  for (int i = 0; i < g_child_count; ++i) {
    kill(g_children[i], signal);
    kill(g_children[i], SIGCONT);  // a stopped child acts on the signal only once it runs
  }
}

}  // namespace

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string file = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st{};
    if (stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(file.c_str(), X_OK) == 0) return true;
  }
  return false;
}

ChildOutcome run_program(const std::vector<std::string>& argv) {
  pid_t pid = 0;
  auto args = c_argv(argv);
  const int e = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (e != 0) return {false, std::string("could not be started: ") + std::strerror(e)};
  return wait_for(pid);
}

ChildProcesses::ChildProcesses() {
  g_child_count = 0;
  g_interrupted = 0;
  struct sigaction sa{};
  sa.sa_handler = pass_on;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

ChildProcesses::~ChildProcesses() {
  for (pid_t p : pids_) {
    if (p > 0) {
      kill(p, SIGTERM);
      kill(p, SIGCONT);
      wait_for(p);
    }
  }
  g_child_count = 0;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool ChildProcesses::start(const std::string& path, const std::vector<std::string>& argv) {
  if (pids_.size() >= size_t(kMaxChildren)) return false;
  auto args = c_argv(argv);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    // Dies with the parent, even when the parent is killed with SIGKILL; and
    // if the parent died before this line, at once.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(2);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    execv(path.c_str(), args.data());
    _exit(127);
  }
  pids_.push_back(pid);
  g_children[g_child_count] = pid;
  g_child_count = g_child_count + 1;
  if (g_interrupted) kill(pid, g_interrupted);  // a signal that came while it started
  return true;
}

ChildOutcome ChildProcesses::wait_all() {
  ChildOutcome first{true, "exited with status 0"};
  for (pid_t& p : pids_) {
    const ChildOutcome o = wait_for(p);
    p = -1;
    if (first.ok && !o.ok) first = o;
  }
  return first;
}

int ChildProcesses::interrupted() { return g_interrupted; }

}  // namespace geofig::cli
