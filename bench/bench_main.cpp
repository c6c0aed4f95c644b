// geofig_bench W1|W2|W3 OUT: one whole-process run of a workload of
// ../shared/WORKLOADS.md, rendering DrawLists built in C++ and writing PNGs.
// bench/run.sh times it (median of 5) beside the peer tools' figures.
#include <cstdio>
#include <filesystem>
#include <string>

#include "render/frame_writer.h"
#include "render/huge_pages.h"
#include "render/png.h"
#include "render/renderer.h"
#include "workloads.h"

int main(int argc, char** argv) {
  geofig::render::relaunch_with_huge_pages(argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: geofig_bench W1|W2|W3 OUT [--backend osmesa|egl] [--csv PATH]\n");
    return 1;
  }
  const std::string w = argv[1], out = argv[2];
  std::string csv = std::string(GEOFIG_BENCH_DIR) + "/w3_points.csv";
  auto backend = geofig::render::Backend::osmesa;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--backend") backend = std::string(argv[i + 1]) == "egl" ? geofig::render::Backend::egl : backend;
    if (std::string(argv[i]) == "--csv") csv = argv[i + 1];
  }
  try {
    geofig::render::Renderer renderer(backend);
    if (w == "W1" || w == "W3") {
      const auto list = w == "W1" ? geofig::bench::w1_dual_basis() : geofig::bench::w3_quaternion_sphere(csv);
      const auto r = renderer.render(list);
      geofig::render::write_file_atomically(out, geofig::render::encode_png(r.image, list.dpi));
    } else if (w == "W2") {
      std::filesystem::create_directories(out);
      geofig::render::FrameWriter writer;  // encodes on the second core while the next frame renders
      for (int k = 0; k < 120; ++k) {
        const auto list = geofig::bench::w2_rotation_frame(k);
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%03d.png", k);
        writer.submit(out + name, renderer.render(list).image, list.dpi);
      }
      writer.finish();
    } else {
      std::fprintf(stderr, "unknown workload %s\n", w.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geofig_bench: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
