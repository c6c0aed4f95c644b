// The notes' figures as scene files: their numbers against independent
// computations, and their images against the goldens.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "../render/golden_check.h"
#include "figure/figure_drawlist.h"
#include "render/renderer.h"
#include "scene/loader.h"

namespace geofig::scene {
namespace {

std::string scene_path(const std::string& stem) { return std::string(GEOFIG_SOURCE_DIR) + "/scenes/" + stem + ".yaml"; }

const Record& object(const Figure& f, const std::string& name) {
  for (const auto& [n, r] : f.objects) {
    if (n == name) return r;
  }
  throw std::runtime_error("no object " + name);
}
Vec3 vec(const Record& r, const char* field) { return vector_field(r, field); }  // a plane vector at z = 0

TEST(Figures, DualBasisAgreesWithTheInverseTranspose) {
  const Figure f = load_scene(scene_path("dual-basis"));
  const Record& b = object(f, "beta");
  const Record& d = object(f, "beta_star");
  Eigen::Matrix3d B;
  B << vec(b, "b1"), vec(b, "b2"), vec(b, "b3");
  const Eigen::Matrix3d D = B.inverse().transpose();  // independent of the core's dual_basis
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(vec(d, ("b" + std::to_string(i + 1)).c_str()).isApprox(D.col(i), 1e-12));
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(D.col(i).dot(B.col(j)), i == j ? 1.0 : 0.0, 1e-12);
  }
}

TEST(Figures, AxisOfMotionAgreesWithAFixedLineOfTheMotion) {
  const Figure f = load_scene(scene_path("fig-6-2-axis-geometry"));
  const Record& m = object(f, "m");
  const Record& a = object(f, "a");
  const Mat3 R = std::get<Mat3>(*m.field("R"));
  const Vec3 o = vec(m, "o_prime");
  const Eigen::AngleAxisd aa(R);  // Eigen's own axis and angle
  EXPECT_NEAR(std::abs(vec(a, "direction").dot(aa.axis())), 1.0, 1e-12);
  EXPECT_NEAR(std::get<double>(*a.field("angle")), aa.angle(), 1e-12);
  // Points of the axis move along the axis by the same amount (z - y = y - x, eq. 6.1).
  const Vec3 P = vec(a, "P"), d = vec(a, "direction");
  for (double s : {0.0, 1.0, -2.0}) {
    const Vec3 x = P + s * d, y = R * x + o, z = R * y + o;
    EXPECT_TRUE((z - y).isApprox(y - x, 1e-12));
    EXPECT_NEAR((y - x).cross(d).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(std::get<std::string>(*a.field("case")), "screw");
}

TEST(Figures, TwoAffineFramesSatisfyEq319) {
  const Figure f = load_scene(scene_path("fig-3-11-two-affine-frames"));
  const Record& F = object(f, "F");
  const Record& G = object(f, "G");
  const Vec3 xF = vec(object(f, "x_in_F"), "value"), xG = vec(object(f, "x_in_G"), "value");
  const Vec3 oG = vec(object(f, "o_prime_in_F"), "value");
  Eigen::Matrix2d BF, BG;
  BF << vec(F, "b1").head<2>(), vec(F, "b2").head<2>();
  BG << vec(G, "b1").head<2>(), vec(G, "b2").head<2>();
  const Eigen::Matrix2d A = BF.inverse() * BG;  // columns: beta' in beta
  EXPECT_TRUE(xF.head<2>().isApprox(A * xG.head<2>() + oG.head<2>(), 1e-12));  // eq. 3.19
}

Vec3 point(const Figure& f, const std::string& name) { return vec(object(f, name), "value"); }

TEST(Figures, ProductOfScalarsBySimilarTriangles) {
  // Fig. 3.2(b): the intersection the core finds is at distance a b from 0.
  const Figure f = load_scene(scene_path("fig-3-2-scalars"));
  const Vec3 a = point(f, "a"), b = point(f, "b"), ab = point(f, "ab");
  EXPECT_NEAR(ab.norm(), a.norm() * b.norm(), 1e-12);
  EXPECT_NEAR(ab.normalized().dot(a.normalized()), 1.0, 1e-12);
}

TEST(Figures, CoordinatesRebuildTheVector) {
  const Figure f = load_scene(scene_path("fig-3-5-coordinates"));
  const Record& F = object(f, "F");
  const Vec3 c = point(f, "c");
  EXPECT_TRUE((c.x() * vec(F, "b1") + c.y() * vec(F, "b2")).isApprox(point(f, "x"), 1e-12));  // eq. 3.11
}

TEST(Figures, TranslatedBasisGivesEqualCoordinates) {
  const Figure f = load_scene(scene_path("fig-3-6-two-origins"));
  EXPECT_TRUE(point(f, "x_in_F").isApprox(point(f, "x_in_G"), 1e-12));
}

TEST(Figures, BoundVectorAdditionCommutes) {
  const Figure f = load_scene(scene_path("fig-3-3-bound-vectors"));
  const Vec3 z = point(f, "z");
  EXPECT_TRUE(z.isApprox(point(f, "z_yx"), 1e-12));
  EXPECT_TRUE(z.isApprox(point(f, "x") + point(f, "y"), 1e-12));  // the parallelogram rule
}

TEST(Figures, SolutionLineSolvesTheSystem) {
  const Figure f = load_scene(scene_path("fig-3-12-solution-line"));
  Eigen::Matrix2d M;
  M << 1, 1, -1, -1;
  const Eigen::Vector2d rhs(2, -2);
  for (const char* p : {"o", "x"}) EXPECT_TRUE((M * point(f, p).head<2>()).isApprox(rhs, 1e-12)) << p;  // eq. 3.20
  EXPECT_NEAR((M * vec(object(f, "u"), "value").head<2>()).norm(), 0.0, 1e-12);                          // eq. 3.22
}

TEST(Figures, RotatedBasisMeasuresTheColumnsOfR) {
  const Figure f = load_scene(scene_path("fig-4-2-rotation-2d"));
  const double t = 35.0 * std::numbers::pi / 180;
  EXPECT_TRUE(point(f, "a1").head<2>().isApprox(Eigen::Vector2d(std::cos(t), std::sin(t)), 1e-12));   // eq. 4.10
  EXPECT_TRUE(point(f, "a2").head<2>().isApprox(Eigen::Vector2d(-std::sin(t), std::cos(t)), 1e-12));
}

TEST(Figures, ScrewStepsAlongTheAxis) {
  const Figure f = load_scene(scene_path("fig-6-1-axis-of-motion"));
  const Vec3 x = point(f, "x"), y = point(f, "y"), z = point(f, "z");
  EXPECT_TRUE((z - y).isApprox(y - x, 1e-12));  // eq. 6.1
  const Vec3 d = vec(object(f, "a"), "direction");
  EXPECT_NEAR((y - x).cross(d).norm(), 0.0, 1e-12);
  // the body: rotated about a, then moved along a by the same step
  for (const char* k : {"1", "2", "3"}) {
    const Vec3 step = point(f, std::string("m") + k) - point(f, std::string("r") + k);
    EXPECT_TRUE(step.isApprox(y - x, 1e-12)) << k;
  }
}

// An animation's first and middle frames (the middle one with its trail
// broken where the Euler vector jumps across the disc).
TEST(AnimationGolden, FirstAndMiddleFrames) {
  const SceneDocument doc = parse_scene(scene_path("anim-euler-disc"));
  ASSERT_TRUE(doc.animation);
  ASSERT_EQ(doc.animation->frame_count(), 48);
  const typeset::Typesetter t;
  render::Renderer r(render::Backend::osmesa);
  for (int k : {0, 36}) {
    const draw::DrawList list = figure::figure_to_drawlist(evaluate_scene(doc, {}, k), t);
    char name[64];
    std::snprintf(name, sizeof name, "anim-euler-disc-%04d", k);
    test::expect_matches_golden(r.render(list).image, list.dpi, name);
  }
}

}  // namespace
}  // namespace geofig::scene
