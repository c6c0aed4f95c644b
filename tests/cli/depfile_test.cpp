// render --depfile: a make rule per scene naming its outputs, the scene and
// every file it loaded; written only once every figure is.
#include <gtest/gtest.h>

#include "run_geofig.h"

namespace {

using namespace geofig_cli_test;

const std::string kSource = GEOFIG_SOURCE_DIR;

TEST(Depfile, NamesTheOutputsTheSceneAndTheFilesItLoaded) {
  const fs::path dir = scratch("depfile") / "out dir";  // a space, escaped as make reads it
  const fs::path deps = dir.parent_path() / "figs.d";
  const std::string rigid = kSource + "/scenes/fig-4-1-rigid-motion.yaml", dual = kSource + "/scenes/dual-basis.yaml";
  const Outcome o = geofig("render " + rigid + " " + dual + " --format pdf,png --dpi 60 -o '" + dir.string() + "' --depfile " +
                           deps.string());
  ASSERT_EQ(o.status, 0) << o.err;
  std::string out = dir.string();
  for (size_t at = out.find(' '); at != std::string::npos; at = out.find(' ', at + 2)) out.insert(at, "\\");
  EXPECT_EQ(bytes(deps), out + "/fig-4-1-rigid-motion.pdf " + out + "/fig-4-1-rigid-motion.png: \\\n  " + rigid +
                             " \\\n  " + kSource + "/scenes/meshes/bracket.obj\n" + out + "/dual-basis.pdf " + out +
                             "/dual-basis.png: \\\n  " + dual + "\n");
}

TEST(Depfile, NamesTheStyleFileASceneReads) {
  const fs::path dir = scratch("depfile-style");
  const fs::path scene = dir / "fig.yaml", style = dir / "course.yaml", deps = dir / "fig.d";
  std::ofstream(style) << "font: pagella\nlabel: 10\n";
  std::ofstream(scene) << "figure: {style: course.yaml}\ndraw:\n  - {vector: [1, 0, 0], label: 'v'}\n";
  const Outcome o = geofig("render " + scene.string() + " --dpi 60 -o " + (dir / "out").string() + " --depfile " + deps.string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(bytes(deps), (dir / "out" / "fig.png").string() + ": \\\n  " + scene.string() + " \\\n  " + style.string() + "\n");
}

TEST(Depfile, NotWrittenWhenAFigureFailsNorFromStandardInput) {
  const fs::path dir = scratch("depfile-bad");
  const fs::path bad = dir / "bad.yaml", deps = dir / "figs.d";
  std::ofstream(bad) << "draw:\n  - vectr: [1, 0, 0]\n";
  Outcome o = geofig("render " + kSource + "/scenes/dual-basis.yaml " + bad.string() + " --dpi 60 -o " + dir.string() +
                     " --depfile " + deps.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_FALSE(fs::exists(deps));
  o = geofig("render - --depfile " + deps.string() + " < " + bad.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("geofig render: error: --depfile names the files a figure was made from, and standard input is none"),
            std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(deps));
}

}  // namespace
