// The geofig command as a user runs it: exit codes, messages, and no file
// written or overwritten on bad input.
#include <gtest/gtest.h>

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
