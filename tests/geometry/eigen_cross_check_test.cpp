// An independent cross-check against Eigen's AngleAxis and Quaternion.
#include <Eigen/Geometry>

#include "geometry/angle_axis.h"
#include "geometry/euler_vector.h"
#include "geometry/quaternion.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

TEST(EigenCrossCheck, RandomSamples) {
  test::Random r(2026);
  for (int i = 0; i < 500; ++i) {
    const AngleAxis aa{r.uniform(-test::kPi, test::kPi), r.unit_vector()};
    const Eigen::AngleAxisd eaa(aa.angle, aa.axis);
    EXPECT_TRUE(near(rotation_from_angle_axis(aa), eaa.toRotationMatrix(), 1e-13));
    EXPECT_TRUE(near(exp_euler_vector(aa.angle * aa.axis), eaa.toRotationMatrix(), 1e-13));
    const Eigen::Quaterniond eq(eaa);
    const Quaternion q = quaternion_from_angle_axis(aa);
    EXPECT_NEAR(std::abs(q.dot(Vec4(eq.w(), eq.x(), eq.y(), eq.z()))), 1.0, 1e-13);
    const Eigen::Quaterniond from_matrix(eaa.toRotationMatrix());
    const Quaternion ours = quaternion_from_rotation(eaa.toRotationMatrix());
    EXPECT_NEAR(std::abs(ours.dot(Vec4(from_matrix.w(), from_matrix.x(), from_matrix.y(), from_matrix.z()))), 1.0,
                1e-12);
    // Composition against Eigen's quaternion product.
    const AngleAxis bb{r.uniform(-3, 3), r.unit_vector()};
    const Eigen::Quaterniond eb(Eigen::AngleAxisd(bb.angle, bb.axis));
    const Eigen::Quaterniond prod = eb * eq;
    const Quaternion ours_prod = quaternion_product(quaternion_from_angle_axis(bb), q);
    EXPECT_TRUE(near(ours_prod, Vec4(prod.w(), prod.x(), prod.y(), prod.z()), 1e-13));
    const Vec3 x = r.vector();
    EXPECT_TRUE(near(rotate_by_quaternion(q, x), Vec3(eq * x), 1e-12));
  }
}

}  // namespace
}  // namespace geofig::geometry
