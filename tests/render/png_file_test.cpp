// PNG files read without trusting them, and files written so that no fault
// leaves a wrong one: no GL needed.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <iterator>

#include "render/atomic_file.h"
#include "render/context.h"
#include "render/png.h"

namespace geofig::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "png-file" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<uint8_t> sample_png() {
  Image img{3, 2, std::vector<uint8_t>(24, 90)};
  return encode_png(img, 300, {{"geofig-frame", "scene=abc frame=7"}});
}

void put(const fs::path& p, const std::vector<uint8_t>& bytes) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

TEST(PngFile, AWholeFileIsWholeAndItsTextIsRead) {
  const fs::path d = scratch("whole");
  put(d / "a.png", sample_png());
  const PngFileCheck c = check_png_file(d / "a.png");
  EXPECT_TRUE(c.whole);
  EXPECT_EQ(c.text.at("geofig-frame"), "scene=abc frame=7");
}

TEST(PngFile, EveryTruncationIsNotWhole) {
  const fs::path d = scratch("truncated");
  const auto png = sample_png();
  for (size_t n = 0; n < png.size(); ++n) {
    put(d / "t.png", std::vector<uint8_t>(png.begin(), png.begin() + long(n)));
    EXPECT_FALSE(check_png_file(d / "t.png").whole) << "truncated to " << n << " of " << png.size() << " bytes";
  }
  auto longer = png;
  longer.push_back(0);
  put(d / "t.png", longer);
  EXPECT_FALSE(check_png_file(d / "t.png").whole) << "bytes after IEND";
}

TEST(PngFile, EveryFlippedByteIsCaught) {
  const fs::path d = scratch("flipped");
  const auto png = sample_png();
  for (size_t i = 0; i < png.size(); ++i) {
    auto bad = png;
    bad[i] ^= 0x10;
    put(d / "f.png", bad);
    EXPECT_FALSE(check_png_file(d / "f.png").whole) << "byte " << i << " flipped";
  }
}

// Issue #10: a tEXt length of 4 GiB made the reader read (or allocate) 4 GiB.
TEST(PngFile, AHugeChunkLengthIsNeverTrusted) {
  const fs::path d = scratch("huge-length");
  auto png = sample_png();
  const size_t at = std::string(png.begin(), png.end()).find("tEXt") - 4;
  for (uint32_t n : {0xFFFFFFFFu, 0x7FFFFFFFu, 0x80000000u, 0x0FFFFFF0u}) {
    auto bad = png;
    bad[at] = uint8_t(n >> 24);
    bad[at + 1] = uint8_t(n >> 16);
    bad[at + 2] = uint8_t(n >> 8);
    bad[at + 3] = uint8_t(n);
    put(d / "h.png", bad);
    const PngFileCheck c = check_png_file(d / "h.png");
    EXPECT_FALSE(c.whole);
    EXPECT_TRUE(c.text.empty());
    EXPECT_TRUE(read_png_text(d / "h.png").empty());
  }
  EXPECT_FALSE(check_png_file(d / "no-such.png").whole);
  EXPECT_FALSE(check_png_file(d).whole) << "a directory";
}

TEST(AtomicFile, StaleTemporaryFilesOfDeadProcessesAreRemoved) {
  const fs::path d = scratch("stale");
  // A process that has exited: its pid is free (until reused, which the test cannot cause).
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  const std::string mine = temporary_path_for(d / "x.png").filename().string();
  const std::string host_part = mine.substr(0, mine.rfind('-') + 1);  // "x.png.tmp-HOST-"
  put(d / (host_part + std::to_string(child)), {1, 2, 3});
  put(d / mine, {1});                                                   // this process: alive
  put(d / ("y.png.tmp-some-other-host-" + std::to_string(child)), {1});  // another host's: unknown
  put(d / "z.png", {1});
  // ffmpeg's, the video's extension kept after the pid: as stale; a name that only looks alike is not one.
  const std::string video = temporary_path_keeping_extension(d / "v.mp4").filename().string();
  const std::string video_part = video.substr(0, video.rfind('-') + 1);  // "v.mp4.tmp-HOST-"
  put(d / (video_part + std::to_string(child) + ".mp4"), {1});
  put(d / (video_part + std::to_string(child) + ".mp4.bak"), {1});
  put(d / (video_part + std::to_string(child) + "x"), {1});
  EXPECT_EQ(remove_stale_temporary_files(d), 2);
  EXPECT_FALSE(fs::exists(d / (video_part + std::to_string(child) + ".mp4")));
  EXPECT_TRUE(fs::exists(d / (video_part + std::to_string(child) + ".mp4.bak")));
  EXPECT_TRUE(fs::exists(d / (video_part + std::to_string(child) + "x")));
  EXPECT_FALSE(fs::exists(d / (host_part + std::to_string(child))));
  EXPECT_TRUE(fs::exists(d / mine));
  EXPECT_TRUE(fs::exists(d / ("y.png.tmp-some-other-host-" + std::to_string(child))));
  EXPECT_TRUE(fs::exists(d / "z.png"));
}

// A tmpfs of a few KiB: a full disk and a read-only folder, for real. Needs
// root (CI runs as root); elsewhere the test says why it skipped.
class SmallDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    // One mount point per test: ctest runs them in parallel processes.
    dir_ = scratch(std::string("small-disk-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    if (geteuid() != 0 || mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  fs::path dir_;
  bool mounted_ = false;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

size_t entries(const fs::path& d) {
  size_t n = 0;
  for (auto it = fs::directory_iterator(d); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

TEST_F(SmallDisk, AFullDiskKeepsTheOldFileAndLeavesNoTemporaryFile) {
  put(dir_ / "fig.png", {'o', 'l', 'd'});
  const std::vector<uint8_t> big(200 * 1024, 7);
  EXPECT_THROW(write_file_atomically(dir_ / "fig.png", big), RenderError);
  EXPECT_EQ(slurp(dir_ / "fig.png"), "old");
  EXPECT_EQ(entries(dir_), 1u) << "a temporary file was left";
}

TEST_F(SmallDisk, AReadOnlyFolderKeepsTheOldFile) {
  put(dir_ / "fig.png", {'o', 'l', 'd'});
  ASSERT_EQ(mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, "size=64k"), 0) << std::strerror(errno);
  EXPECT_THROW(write_file_atomically(dir_ / "fig.png", {1, 2, 3}), RenderError);
  EXPECT_EQ(slurp(dir_ / "fig.png"), "old");
  EXPECT_EQ(entries(dir_), 1u);
}

}  // namespace
}  // namespace geofig::render
