// The approved digests of a golden: accepting on a platform supersedes that
// platform's earlier digests, and keeps the other platforms'.
#include "golden/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace geofig::golden {
namespace {

namespace fs = std::filesystem;

TEST(Manifest, AcceptingSupersedesTheSamePlatformsDigests) {
  const fs::path dir = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "manifest";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path m = dir / "fig.digests";
  ASSERT_TRUE(record_approval(m, "fig", "aaaa000000000001", "llvmpipe, Mesa 22.3.6, AMD EPYC", "first look"));
  ASSERT_TRUE(record_approval(m, "fig", "bbbb000000000002", "llvmpipe, Mesa 25.0, Intel Xeon", "second platform"));
  EXPECT_EQ(read_approved_digests(m), (std::set<std::string>{"aaaa000000000001", "bbbb000000000002"}));
  ASSERT_TRUE(record_approval(m, "fig", "cccc000000000003", "llvmpipe, Mesa 22.3.6, AMD EPYC", "labels changed"));
  EXPECT_EQ(read_approved_digests(m), (std::set<std::string>{"bbbb000000000002", "cccc000000000003"}))
      << "the old rendering of this platform must no longer pass";
  std::ifstream in(m);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("# superseded: aaaa000000000001    llvmpipe, Mesa 22.3.6, AMD EPYC; first look"), std::string::npos)
      << text;
  EXPECT_EQ(text.rfind("# Approved digests of fig.png", 0), 0u) << "a new file starts with its header";
}

}  // namespace
}  // namespace geofig::golden
