// geofig run unattended: killed mid-write, resumed, signalled,
// run twice at once, out of disk, given hostile names and numbers. Every
// interruption happens at a known frame (GEOFIG_FAULT, frame_writer.h), never
// after a time, so the tests mean the same on fast and slow machines.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstring>
#include <set>
#include <sstream>
#include <thread>

#include "run_geofig.h"

extern char** environ;

namespace {

using namespace geofig_cli_test;

const std::string kAnim = std::string(GEOFIG_SOURCE_DIR) + "/scenes/anim-euler-disc.yaml";
const std::string kDual = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";

ino_t inode(const fs::path& p) {
  struct stat st{};
  return stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// Frames 0..23 rendered once, without interruption: what every resumed or
// concurrent run must reproduce byte for byte.
const fs::path& reference_frames() {
  static const fs::path dir = [] {
    const fs::path d = scratch("reliability-reference-" + std::to_string(getpid()));
    EXPECT_EQ(geofig("animate " + kAnim + " -o " + d.string() + " --frames 0:23").status, 0);
    return d;
  }();
  return dir;
}

void expect_same_frames(const fs::path& dir) {
  const auto want = pngs(reference_frames()), got = pngs(dir);
  ASSERT_EQ(got, want);
  for (const auto& f : want) EXPECT_EQ(bytes(dir / f), bytes(reference_frames() / f)) << f;
  EXPECT_TRUE(temporary_files(dir).empty());
}

TEST(Reliability, KilledMidWriteResumesToTheSameFiles) {
  const fs::path dir = scratch("killed");
  // SIGKILL when the 6th frame's temporary file is complete, before its rename.
  const Outcome killed = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:23",
                                "env -u CI GEOFIG_FAULT=kill-after-files:5");
  EXPECT_EQ(killed.status, 128 + SIGKILL) << "the run was not killed: " << killed.err;  // as the shell reports it
  ASSERT_EQ(pngs(dir).size(), 5u);
  ASSERT_EQ(temporary_files(dir).size(), 1u) << "a kill -9 mid-write leaves its temporary file";
  const ino_t kept = inode(dir / "anim-euler-disc-0002.png");
  const Outcome again = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:23");
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_frames(dir);
  EXPECT_EQ(inode(dir / "anim-euler-disc-0002.png"), kept) << "a whole frame of the same key was rendered again";
}

TEST(Reliability, ATruncatedOrDamagedFrameIsRenderedAgain) {
  const fs::path dir = scratch("truncated");
  ASSERT_EQ(geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:23").status, 0);
  fs::resize_file(dir / "anim-euler-disc-0003.png", fs::file_size(dir / "anim-euler-disc-0003.png") / 2);
  {
    std::fstream f(dir / "anim-euler-disc-0007.png", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x55');
  }
  // --video refuses the damaged frames rather than let ffmpeg skip them.
  const Outcome video = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:23 --shard 0/24 --video " +
                               (dir / "v.mp4").string());
  if (video.status == 0) {
    // shard 0/24 renders frame 0 only; frames 3 and 7 are still damaged.
    ADD_FAILURE() << "--video accepted a truncated frame";
  } else {
    EXPECT_NE(video.err.find("anim-euler-disc-0003.png is not a whole PNG"), std::string::npos) << video.err;
  }
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  ASSERT_EQ(geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:23").status, 0);
  expect_same_frames(dir);
}

TEST(Reliability, ResumeKeepsOnlyFramesOfTheSameKey) {
  const fs::path dir = scratch("key");
  const fs::path scene = dir / "moving.yaml";
  std::ofstream(scene) << "figure: {size: [200, 150], dpi: 100}\n"
                          "params: {r: 1}\n"
                          "animate: {frames: 4, params: {t: {from: 0, to: 1}}}\n"
                          "draw:\n  - point: [\"r*cos(t)\", \"r*sin(t)\", 0]\n";
  const fs::path out = dir / "frames";
  auto run = [&](const std::string& extra) {
    const Outcome o = geofig("animate " + scene.string() + " -o " + out.string() + " " + extra);
    EXPECT_EQ(o.status, 0) << o.err;
    return inode(out / "moving-0001.png");
  };
  const ino_t first = run("");
  EXPECT_EQ(run(""), first) << "the same run again renders nothing";
  const ino_t param = run("--param r=2");
  EXPECT_NE(param, first) << "another --param kept a stale frame";
  EXPECT_EQ(run("--param r=2"), param);
  EXPECT_NE(run("--param r=2 --dpi 120"), param) << "another dpi kept a stale frame";
  const ino_t sized = run("--param r=2 --dpi 120 --size 300x200");
  EXPECT_EQ(run("--param r=2 --dpi 120 --size 300x200"), sized);
  // The scene's text is part of the key: an edit renders again.
  std::ofstream(scene, std::ios::app) << "  - point: [0, 0, 1]\n";
  EXPECT_NE(run("--param r=2 --dpi 120 --size 300x200"), sized) << "an edited scene kept a stale frame";
  const std::string text = bytes(out / "moving-0001.png");
  EXPECT_NE(text.find("version="), std::string::npos) << "the key records geofig's version";
  EXPECT_NE(text.find("renderer="), std::string::npos) << "the key records the GL renderer";
}

TEST(Reliability, TwoWritersOfTheSameFramesNeverLeaveACorruptFrame) {
  const fs::path dir = scratch("concurrent");
  const std::string cmd = std::string(GEOFIG_EXE) + " animate " + kAnim + " -o " + dir.string() + " --frames 0:23";
  const std::string both = "env -u CI sh -c '" + cmd + " >/dev/null 2>&1 & " + cmd + " >/dev/null 2>&1 & wait'";
  ASSERT_EQ(std::system(both.c_str()), 0);
  expect_same_frames(dir);
}

// The children of `animate --jobs` die with their parent: by SIGTERM (passed
// on) and by SIGKILL (the kernel's parent-death signal). Each child stops
// itself after its first frame, so the parent is signalled at a known moment.
std::vector<pid_t> children_of(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children");
  std::vector<pid_t> out;
  for (pid_t p; in >> p;) out.push_back(p);
  return out;
}

char state_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), {});
  const auto close = stat.rfind(')');
  return close == std::string::npos || close + 2 >= stat.size() ? '?' : stat[close + 2];
}

bool alive(pid_t pid) { return kill(pid, 0) == 0 && state_of(pid) != 'Z'; }

// Polls `done` every 20 ms for at most a minute: a wait for an event, whose
// outcome does not depend on how fast the machine is.
template <class F>
bool eventually(F done) {
  for (int i = 0; i < 3000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void jobs_die_with_parent(int signal, const std::string& name) {
  const fs::path dir = scratch(name);
  std::vector<std::string> args{GEOFIG_EXE, "animate", kAnim, "-o", dir.string(), "--frames", "0:23", "--jobs", "2"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env{"GEOFIG_FAULT=stop-after-files:1", "PATH=/usr/bin:/bin"};
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t parent = 0;
  ASSERT_EQ(posix_spawn(&parent, GEOFIG_EXE, nullptr, nullptr, argv.data(), envp.data()), 0);
  std::vector<pid_t> kids;
  // geofig re-executes itself once (huge pages), so the pid stays the parent's.
  ASSERT_TRUE(eventually([&] {
    kids = children_of(parent);
    return kids.size() == 2 && state_of(kids[0]) == 'T' && state_of(kids[1]) == 'T';
  })) << "the two jobs did not each write a frame and stop";
  ASSERT_EQ(kill(parent, signal), 0);
  int status = 0;
  ASSERT_EQ(waitpid(parent, &status, 0), parent);
  if (signal == SIGTERM) {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << "status " << status;
  }
  for (pid_t k : kids) EXPECT_TRUE(eventually([&] { return !alive(k); })) << "job " << k << " outlived its parent";
  EXPECT_EQ(pngs(dir).size(), 2u);
}

TEST(Reliability, JobsDieWhenTheirParentIsTerminated) { jobs_die_with_parent(SIGTERM, "jobs-term"); }
TEST(Reliability, JobsDieWhenTheirParentIsKilled) { jobs_die_with_parent(SIGKILL, "jobs-kill"); }

TEST(Reliability, VideoFileNamesAreNeverShell) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = scratch("video-name");
  const std::string name = "v'; touch INJECTED; echo '.mp4";  // run in dir: a shell would make dir/INJECTED
  const std::string in_dir = "cd " + dir.string() + " && env -u CI";
  const Outcome o = geofig("animate " + kAnim + " -o . --frames 0:3 --video \"" + name + "\"", in_dir);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_FALSE(fs::exists(dir / "INJECTED")) << "the file name ran as a shell command";
  EXPECT_TRUE(fs::exists(dir / name)) << "a name with a quote is an ordinary file name";
  // A name that looks like an option is a file name too.
  const Outcome dash = geofig("animate " + kAnim + " -o . --frames 0:3 --video -y.mp4", in_dir);
  EXPECT_EQ(dash.status, 0) << dash.err;
  EXPECT_TRUE(fs::exists(dir / "-y.mp4"));
}

TEST(Reliability, FfmpegFailureIsReported) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = scratch("video-fails");
  const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:1 --video " + (dir / "no/such/dir/v.mp4").string());
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("error: ffmpeg exited with status"), std::string::npos) << o.err;
  EXPECT_EQ(o.out.find("wrote"), std::string::npos) << o.out;
}

TEST(Reliability, NumbersThatDoNotFitAreRefused) {
  const std::string base = "animate " + kAnim + " -o " + scratch("numbers").string() + " ";
  for (const std::string& bad : {"--shard 1/99999999999", "--shard 99999999999/2", "--frames 0:-1294967297",
                                 "--frames 0:4294967296", "--frames 0:48", "--jobs 99999999999", "--jobs 2x",
                                 "--size 99999999999x10", "--size 8193x8193"}) {
    const Outcome o = geofig(base + bad);
    EXPECT_EQ(o.status, 1) << bad << ": " << o.err;
    EXPECT_NE(o.err.find("error: "), std::string::npos) << bad;
  }
  EXPECT_NE(geofig(base + "--frames 0:48").err.find("goes past the scene's frames 0 to 47"), std::string::npos);
}

// A disk that fills up: the old figure stays, no temporary file is left, and
// no "scene -> file" success line is printed. Needs root to mount a tmpfs.
TEST(Reliability, AFullDiskPrintsNoSuccessAndKeepsTheOldFigure) {
  const fs::path dir = scratch("full-disk");
  if (geteuid() != 0 || mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=16k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  }
  std::ofstream(dir / "dual-basis.png") << "the old figure";
  const Outcome o = geofig("render " + kDual + " -o " + dir.string());
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(o.out.find("->"), std::string::npos) << "a success line for a file not written: " << o.out;
  EXPECT_NE(o.err.find("No space left on device"), std::string::npos) << o.err;
  EXPECT_EQ(bytes(dir / "dual-basis.png"), "the old figure");
  EXPECT_TRUE(temporary_files(dir).empty());
  umount2(dir.c_str(), MNT_DETACH);
}

// watch keeps watching a mesh after a render that failed before reaching it,
// and wakes on a change of permissions.
TEST(Reliability, WatchKeepsWatchingAfterAFailedLoad) {
  const fs::path dir = scratch("watch");
  fs::copy_file(fs::path(GEOFIG_SOURCE_DIR) / "scenes/meshes/bracket.obj", dir / "body.obj");
  const fs::path scene = dir / "body.yaml";
  const std::string text = "figure: {size: [200, 150], dpi: 100}\ndraw:\n  - mesh: {file: body.obj}\n";
  std::ofstream(scene) << text;
  const std::string log = (dir / "log").string();
  const std::string cmd = "env -u CI " + std::string(GEOFIG_EXE) + " watch " + scene.string() + " -o " + (dir / "out").string() +
                          " >" + log + " 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  pid_t pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  auto renders = [&] {
    const std::string l = bytes(log);
    size_t n = 0;
    for (size_t at = l.find(" -> "); at != std::string::npos; at = l.find(" -> ", at + 1)) ++n;
    return n;
  };
  auto errors = [&] {
    const std::string l = bytes(log);
    return l.find("does not exist") != std::string::npos;
  };
  EXPECT_TRUE(eventually([&] { return renders() == 1; })) << bytes(log);
  fs::rename(dir / "body.obj", dir / "away.obj");
  std::ofstream(scene) << text;  // saved: renders, and fails, the mesh is gone
  EXPECT_TRUE(eventually(errors)) << bytes(log);
  fs::rename(dir / "away.obj", dir / "body.obj");  // back: renders again
  EXPECT_TRUE(eventually([&] { return renders() == 2; })) << bytes(log);
  fs::permissions(dir / "body.obj", fs::perms::owner_read, fs::perm_options::replace);  // chmod: renders again
  EXPECT_TRUE(eventually([&] { return renders() == 3; })) << bytes(log);
  kill(pid, SIGTERM);
}


// A render killed (SIGKILL) while its first file's temporary is complete:
// `dir` holds that temporary file, as a kill -9 mid-write leaves it.
void leave_a_stale_temporary(const fs::path& dir) {
  const Outcome killed = geofig("render " + kDual + " -o " + dir.string(), "env -u CI GEOFIG_FAULT=kill-after-files:0");
  ASSERT_EQ(killed.status, 128 + SIGKILL) << "the render was not killed: " << killed.err;
  ASSERT_EQ(temporary_files(dir).size(), 1u);
}

// watch started with its output to `log`, without a shell (whose background
// jobs ignore SIGINT); the pid, once its first render is announced.
pid_t start_watch(const fs::path& scene, const fs::path& out, const fs::path& log) {
  std::vector<std::string> args{GEOFIG_EXE, "watch", scene.string(), "-o", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, GEOFIG_EXE, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  EXPECT_EQ(spawned, 0);
  EXPECT_TRUE(eventually([&] { return bytes(log).find(" -> ") != std::string::npos; })) << bytes(log);
  return pid;
}

// Every command that writes sweeps the folder it writes into of the
// temporary files of dead processes: not animate alone.
TEST(Reliability, EveryWritingCommandSweepsStaleTemporaries) {
  const fs::path dir = scratch("sweep");
  const std::string anim = "animate " + kAnim + " --frames 0:0 -o ";
  const std::vector<std::pair<std::string, std::string>> commands{
      {"render", "render " + kAnim + " -o "},
      {"render -o FILE.pdf", "render " + kAnim + " -o FILE/fig.pdf"},
      {"animate", anim},
      {"sheet", "sheet -o FILE/sheet.svg"},
      {"report", "report FILE"}};
  for (size_t i = 0; i < commands.size(); ++i) {
    const auto& [what, command] = commands[i];
    const fs::path d = dir / std::to_string(i);
    leave_a_stale_temporary(d);
    std::string args = command;
    if (const auto at = args.find("FILE"); at != std::string::npos) args.replace(at, 4, d.string());
    else args += d.string();
    const Outcome o = geofig(args);
    EXPECT_EQ(o.status, 0) << what << ": " << o.err;
    EXPECT_TRUE(temporary_files(d).empty()) << what << " left a dead process's temporary file";
  }
  // check, in the folder of a failed scene's report (its candidate's).
  const fs::path report = dir / "check-report";
  leave_a_stale_temporary(report / "base");
  const Outcome check = geofig("check " + std::string(GEOFIG_SOURCE_DIR) + "/tests/check/base.yaml --golden " +
                               (dir / "no-goldens").string() + " --report " + report.string());
  EXPECT_EQ(check.status, 1) << "a missing golden fails: " << check.err;
  EXPECT_TRUE(fs::exists(report / "base" / "actual.png")) << check.out;
  EXPECT_TRUE(temporary_files(report / "base").empty()) << "check left a dead process's temporary file";
  // watch, on its first render.
  const fs::path d = dir / "watch";
  leave_a_stale_temporary(d);
  const pid_t pid = start_watch(kDual, d, dir / "watch.log");
  EXPECT_TRUE(temporary_files(d).empty()) << "watch left a dead process's temporary file";
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  // A live process's temporary file is its own: never swept.
  const fs::path live = dir / "live";
  fs::create_directories(live);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const fs::path mine = live / ("fig.png.tmp-" + std::string(host) + "-" + std::to_string(getpid()));
  std::ofstream(mine) << "being written";
  ASSERT_EQ(geofig("render " + kDual + " -o " + live.string()).status, 0);
  EXPECT_TRUE(fs::exists(mine)) << "a live writer's temporary file was removed";
}

// watch, stopped by a signal, exits 128 + its number, as the shell counts it.
TEST(Reliability, WatchExitsWithTheSignalThatStoppedIt) {
  const fs::path dir = scratch("watch-signal");
  for (const int signal : {SIGINT, SIGTERM}) {
    const pid_t pid = start_watch(kDual, dir / "out", dir / ("log-" + std::to_string(signal)));
    ASSERT_EQ(kill(pid, signal), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status)) << "killed by the signal, not stopped by it: " << status;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << "signal " << signal;
  }
}

// A failed or killed ffmpeg leaves no video, not even an empty one, nor its
// temporary file. A stand-in ffmpeg writes part of its output, then fails.
TEST(Reliability, AFailedVideoLeavesNoFile) {
  const fs::path dir = scratch("video-partial");
  fs::create_directories(dir / "bin");
  for (const std::string how : {"exit 1", "kill -9 $$"}) {
    const fs::path fake = dir / "bin" / "ffmpeg";
    std::ofstream(fake) << "#!/bin/sh\nfor last; do :; done\nprintf 'half a video' >\"${last#file:}\"\n" << how << "\n";
    fs::permissions(fake, fs::perms::owner_all);
    const fs::path video = dir / "v.mp4";
    const Outcome o = geofig("animate " + kAnim + " -o " + (dir / "frames").string() + " --frames 0:1 --video " + video.string(),
                             "env -u CI PATH=" + (dir / "bin").string() + ":/usr/bin:/bin");
    EXPECT_EQ(o.status, 2) << how << ": " << o.err;
    EXPECT_NE(o.err.find("error: ffmpeg "), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(video)) << how << ": a partial video was left";
    EXPECT_TRUE(temporary_files(dir).empty()) << how;
  }
}
}  // namespace
