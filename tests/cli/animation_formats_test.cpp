// animate --video in each format its extension names, each decoded again by
// ffprobe (every frame there, in the codec asked for), and an encoder that
// fails leaving no file, not even a partial one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>
#include <sys/stat.h>

#include "run_pdflatex.h"

namespace {

using namespace geofig_cli_test;

const std::string kAnim = std::string(GEOFIG_SOURCE_DIR) + "/scenes/anim-euler-disc.yaml";

// "codec,frames" of the file's first video stream, as ffprobe decodes it.
std::string probe(const fs::path& video) {
  std::string s = command_output("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                 "stream=codec_name,nb_read_frames -of csv=p=0 " + video.string());
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST(AnimationFormats, EachExtensionDecodesWithEveryFrame) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffmpeg is not installed";
  }
  const fs::path dir = scratch("video-formats");
  const std::pair<const char*, const char*> formats[] = {
      {"a.mp4", "h264,6"}, {"a.webm", "vp9,6"}, {"a.gif", "gif,6"}, {"a.apng", "apng,6"}, {"b.GIF", "gif,6"}};
  for (const auto& [name, expected] : formats) {
    const Outcome o = geofig("animate " + kAnim + " -o " + (dir / "frames").string() + " --frames 0:5 --size 241x181 --video " +
                             (dir / name).string());
    ASSERT_EQ(o.status, 0) << name << ": " << o.err;
    EXPECT_NE(o.out.find("wrote " + (dir / name).string()), std::string::npos) << o.out;
    EXPECT_EQ(probe(dir / name), expected) << name;
  }
  EXPECT_TRUE(temporary_files(dir).empty());
}

TEST(AnimationFormats, AnUnknownExtensionIsRefusedBeforeAnyFrame) {
  const fs::path dir = scratch("video-unknown");
  const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:1 --video " + (dir / "a.avi").string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("geofig animate: error: --video " + (dir / "a.avi").string() +
                       ": the format is its extension, .mp4, .webm, .gif or .apng"),
            std::string::npos)
      << o.err;
  EXPECT_TRUE(pngs(dir).empty());
  EXPECT_FALSE(fs::exists(dir / "a.avi"));
}

// An ffmpeg that writes half a file and fails, as a crashed or refused encoder does.
TEST(AnimationFormats, AFailedEncoderLeavesNoFile) {
  const fs::path dir = scratch("video-encoder-fails"), bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nfor a; do last=$a; done\nprintf 'GIF89a partial' > \"${last#file:}\"\n"
                                << "echo 'Error: encoder failed' >&2\nexit 1\n";
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  for (const char* name : {"a.gif", "a.webm", "a.apng"}) {
    const Outcome o = geofig("animate " + kAnim + " -o " + (dir / "frames").string() + " --frames 0:1 --size 120x100 --video " +
                                 (dir / name).string(),
                             "env -u CI PATH=" + bin.string() + ":$PATH");
    EXPECT_EQ(o.status, 2) << name << ": " << o.err;
    EXPECT_NE(o.err.find("error: ffmpeg exited with status 1"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(std::string(name) + " was not written"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / name)) << name;
    EXPECT_TRUE(temporary_files(dir).empty()) << name;
  }
}

TEST(AnimationFormats, PdfFramesAreThePagesOfOneFile) {
  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  const fs::path dir = scratch("animate-pdf");
  const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 2:7 --size 300x250 --format pdf");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("wrote " + (dir / "anim-euler-disc.pdf").string() + " (6 pages)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\\animategraphics[controls]{24}{anim-euler-disc}{}{}"), std::string::npos) << o.out;
  const auto sizes = page_sizes(dir / "anim-euler-disc.pdf");
  ASSERT_EQ(sizes.size(), 6u);
  for (const auto& s : sizes) EXPECT_EQ(s, "108 x 90 pts");  // 300x250 px at the scene's 200 dpi, every page
  EXPECT_TRUE(pngs(dir).empty()) << "--format pdf writes no frame files";
  EXPECT_EQ(distinct_pages(dir / "anim-euler-disc.pdf", 36), 6u) << "each page is its own frame";

}

// LaTeX's animate package takes the file as it is: \animategraphics, as animate prints it, compiles.
TEST(AnimationFormats, PdfFramesCompileWithLatexsAnimatePackage) {
  if (!have("pdflatex") || !tex_has("animate.sty")) {
    GTEST_SKIP() << "pdflatex with the animate package is not installed (texlive-latex-extra): the document is not compiled";
  }
  const fs::path dir = scratch("animate-pdf-latex");
  const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:3 --size 300x250 --format pdf");
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string line = o.out.substr(o.out.find("\\animategraphics"));
  std::ofstream(dir / "doc.tex") << "\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{animate}\n\\begin{document}\n"
                                 << line << "\\end{document}\n";
  std::string console;
  EXPECT_TRUE(pdflatex(dir, "doc.tex", console)) << console;
  EXPECT_EQ(page_sizes(dir / "doc.pdf").size(), 1u);
  // Every frame went into the document: animate reads the pages of the file one by one.
  const std::string log = bytes(dir / "doc.log");
  for (const char* page : {"page=1, ", "page=2, ", "page=3, ", "page=4, "}) {  // <file, id=N, page=K, W x H>
    EXPECT_NE(log.find(page), std::string::npos) << page << " of anim-euler-disc.pdf was not read";
  }
}

TEST(AnimationFormats, PdfFramesRefuseWhatMakesFilesAndWriteNothingOnAFailedFrame) {
  const fs::path dir = scratch("animate-pdf-bad");
  for (const char* bad : {"--jobs 2", "--shard 0/2", "--video x.mp4"}) {
    const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --format pdf " + bad);
    EXPECT_EQ(o.status, 1) << bad;
    EXPECT_NE(o.err.find("geofig animate: error: --format pdf writes every frame into one file, so it takes no --shard, --jobs or --video"),
              std::string::npos) << o.err;
  }
  EXPECT_NE(geofig("animate " + kAnim + " -o " + dir.string() + " --format svg").err.find("--format svg: animate writes png"),
            std::string::npos);
  // A frame whose figure is refused (here: over the vector pages' pixel limit) leaves no PDF.
  const Outcome o = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:1 --size 5000x4000 --format pdf");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("(frame 0)"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir / "anim-euler-disc.pdf"));
  EXPECT_TRUE(temporary_files(dir).empty());
}

}  // namespace
