#include "typeset/glyph_profile.h"

#include <algorithm>
#include <array>

namespace geofig::typeset {

namespace {

using P = std::array<double, 2>;

// The part of segment a-b with y in [lo, hi] (y up), widened into `right`.
void reach(const P& a, const P& b, double lo, double hi, std::optional<double>& right) {
  const auto take = [&](double x) { right = right ? std::max(*right, x) : x; };
  const auto inside = [&](const P& p) { return p[1] >= lo && p[1] <= hi; };
  if (inside(a)) take(a[0]);
  if (inside(b)) take(b[0]);
  for (const double y : {lo, hi}) {  // where the segment crosses the band's edges
    if ((a[1] - y) * (b[1] - y) < 0) take(a[0] + (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]));
  }
}

}  // namespace

std::optional<double> ink_right_in_band(const Font& font, uint32_t glyph, double y_lo, double y_hi) {
  base::Outline o;
  font.append_outline(glyph, font.units_per_em(), 0, 0, o);  // one pixel per font unit, y down
  std::optional<double> right;
  P start{0, 0}, pen{0, 0};
  size_t i = 0;
  const auto up = [](const P& p) { return P{p[0], -p[1]}; };
  for (const base::Outline::Op op : o.ops) {
    switch (op) {
      case base::Outline::Op::move:
        start = pen = up(o.points[i++]);
        break;
      case base::Outline::Op::line: {
        const P q = up(o.points[i++]);
        reach(pen, q, y_lo, y_hi, right);
        pen = q;
        break;
      }
      case base::Outline::Op::cubic: {
        const P c1 = up(o.points[i]), c2 = up(o.points[i + 1]), q = up(o.points[i + 2]);
        i += 3;
        P prev = pen;
        constexpr int kSteps = 24;  // a glyph's curves are short: 1/24 of one is within a unit
        for (int k = 1; k <= kSteps; ++k) {
          const double t = double(k) / kSteps, s = 1 - t;
          const P p{s * s * s * pen[0] + 3 * s * s * t * c1[0] + 3 * s * t * t * c2[0] + t * t * t * q[0],
                    s * s * s * pen[1] + 3 * s * s * t * c1[1] + 3 * s * t * t * c2[1] + t * t * t * q[1]};
          reach(prev, p, y_lo, y_hi, right);
          prev = p;
        }
        pen = q;
        break;
      }
      case base::Outline::Op::close:
        reach(pen, start, y_lo, y_hi, right);
        pen = start;
        break;
    }
  }
  return right;
}

}  // namespace geofig::typeset
