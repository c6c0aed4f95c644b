// The geofig command as a user runs it: exit codes, messages, and no file
// written or overwritten on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out, err;
};

Outcome geofig(const std::string& args) {
  const fs::path dir = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "cli";
  fs::create_directories(dir);
  const std::string cmd = std::string(GEOFIG_EXE) + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int s = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  return Outcome{WIFEXITED(s) ? WEXITSTATUS(s) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Cli, RendersAScene) {
  const fs::path out = scratch("render");
  const Outcome r = geofig("render " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "dual-basis.png"));
}

TEST(Cli, BadInputWritesNothingAndKeepsTheOldFile) {
  const fs::path out = scratch("bad");
  const fs::path scene = out / "broken.yaml";
  std::ofstream(scene) << "let:\n  b: {basis: [[1, 0, 0], [2, 0, 0], [0, 0, 1]]}\ndraw:\n  - basis: b\n";
  std::ofstream(out / "broken.png") << "the previous figure";
  const Outcome r = geofig("render " + scene.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(scene.string() + ":2:14: error: the vectors of the basis are not independent"), std::string::npos)
      << r.err;
  std::ifstream in(out / "broken.png");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "the previous figure");
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
}

TEST(Cli, InspectPrintsTheObjects) {
  const Outcome r = geofig("inspect " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"beta_star\": {\"kind\": \"dual basis\", \"b1\": [1, -1, 1], \"b2\": [0, 1, -1], \"b3\": [0, 0, 1]"),
            std::string::npos)
      << r.out;
}

TEST(Cli, UsageErrorsAndHelp) {
  EXPECT_EQ(geofig("render --help").status, 0);
  EXPECT_EQ(geofig("inspect --help").status, 0);
  EXPECT_EQ(geofig("watch --help").status, 0);
  EXPECT_EQ(geofig("frobnicate").status, 1);
  EXPECT_EQ(geofig("render no/such/scene.yaml").status, 1);
  EXPECT_EQ(geofig("render --size 99999x10 x.yaml").status, 1);
}

TEST(Cli, UnwritableOutputIsAnEnvironmentFailure) {
  const Outcome r = geofig("render " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o /proc/nope");
  EXPECT_EQ(r.status, 2) << r.err;
}

}  // namespace

namespace {

std::vector<std::string> pngs(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

const std::string kAnim = std::string(GEOFIG_SOURCE_DIR) + "/scenes/anim-euler-disc.yaml";

TEST(Animate, ShardsCoverEveryFrameOnce) {
  const fs::path dir = scratch("shards");
  for (int k = 0; k < 3; ++k) {
    const fs::path part = dir / std::to_string(k);
    ASSERT_EQ(geofig("animate " + kAnim + " -o " + part.string() + " --frames 0:11 --shard " + std::to_string(k) + "/3").status, 0);
  }
  std::vector<std::string> all;
  for (int k = 0; k < 3; ++k) {
    for (const auto& f : pngs(dir / std::to_string(k))) all.push_back(f);
  }
  std::sort(all.begin(), all.end());
  ASSERT_EQ(all.size(), 12u);  // 12 frames, each in exactly one shard
  EXPECT_TRUE(std::adjacent_find(all.begin(), all.end()) == all.end());
  EXPECT_EQ(all.front(), "anim-euler-disc-0000.png");
  EXPECT_EQ(all.back(), "anim-euler-disc-0011.png");
}

TEST(Animate, InterruptedRunResumesToTheSameFiles) {
  const fs::path whole = scratch("whole"), resumed = scratch("resumed");
  ASSERT_EQ(geofig("animate " + kAnim + " -o " + whole.string() + " --frames 0:23").status, 0);
  // Start a run and kill it part-way; then run again.
  const std::string cmd = "timeout -s KILL 0.8 " + std::string(GEOFIG_EXE) + " animate " + kAnim + " -o " +
                          resumed.string() + " --frames 0:23 >/dev/null 2>&1";
  (void)std::system(cmd.c_str());
  const size_t before = pngs(resumed).size();
  const Outcome again = geofig("animate " + kAnim + " -o " + resumed.string() + " --frames 0:23");
  ASSERT_EQ(again.status, 0) << again.err;
  const auto a = pngs(whole), b = pngs(resumed);
  ASSERT_EQ(a, b);
  for (const auto& f : a) EXPECT_EQ(bytes(whole / f), bytes(resumed / f)) << f;
  for (const auto& e : fs::directory_iterator(resumed)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
  EXPECT_LT(before, a.size()) << "the run was not interrupted; the test proves nothing";
}

TEST(Animate, AFrameEqualsTheSceneRenderedWithItsParameter) {
  const fs::path dir = scratch("same-frame");
  const std::string w2 = std::string(GEOFIG_SOURCE_DIR) + "/bench/w2-rotation.yaml";
  ASSERT_EQ(geofig("animate " + w2 + " -o " + (dir / "anim").string() + " --frames 30:30").status, 0);
  // frame 30 of a 120-frame loop from 0 to 2 pi: theta = 2 pi 30 / 120
  const double theta = 0 + (2 * 3.14159265358979323846 - 0) * (30.0 / 120.0);
  char param[64];
  std::snprintf(param, sizeof param, "theta=%.17g", theta);
  ASSERT_EQ(geofig("render " + w2 + " --param " + param + " -o " + (dir / "render").string()).status, 0);
  // Same pixels; the frame's PNG also records the scene it came from.
  const std::string frame = bytes(dir / "anim" / "w2-rotation-0030.png");
  const std::string still = bytes(dir / "render" / "w2-rotation.png");
  ASSERT_FALSE(frame.empty());
  auto idat = [](const std::string& png) { return png.substr(png.find("IDAT")); };
  EXPECT_EQ(idat(frame), idat(still));
}

TEST(Animate, VideoThroughFfmpeg) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = scratch("video");
  const Outcome r = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:7 --video " + (dir / "a.mp4").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "a.mp4"), 1000u);
}

TEST(Animate, RefusesAStillSceneAndBadOptions) {
  EXPECT_EQ(geofig("animate " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o /tmp").status, 1);
  EXPECT_EQ(geofig("animate " + kAnim + " -o /tmp --shard 3/3").status, 1);
  EXPECT_EQ(geofig("animate " + kAnim + " -o /tmp --frames 5:2").status, 1);
}

}  // namespace
