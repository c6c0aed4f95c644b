#include "geometry/motion.h"

#include "geometry/rotation.h"

namespace geofig::geometry {

Result<Motion> make_motion(const Mat3& R, const Vec3& o_prime) {
  if (auto ok = check_rotation(R); !ok) return ok.error();
  if (!o_prime.allFinite()) return make_error(ErrorKind::dimension_mismatch, "o' has a NaN or infinite coordinate");
  return Motion{R, o_prime};
}

Vec3 alias_to_beta(const Motion& m, const Vec3& x_prime_in_beta_prime) {
  return m.R * x_prime_in_beta_prime + m.o_prime;  // eq. 4.4
}

Vec3 alias_to_beta_prime(const Motion& m, const Vec3& x_in_beta) {
  return m.R.transpose() * (x_in_beta - m.o_prime);  // eq. 4.5 with eq. 4.12
}

Vec3 alibi(const Motion& m, const Vec3& x_in_beta) {
  return m.R * x_in_beta + m.o_prime;  // eq. 4.7
}

MovedFrame moved_frame(const Motion& m) { return MovedFrame{m.o_prime, m.R}; }

}  // namespace geofig::geometry
