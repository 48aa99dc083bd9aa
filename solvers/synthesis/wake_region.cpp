#include "synthesis/wake_region.h"

#include <algorithm>
#include <limits>

namespace wake {

Domain wakeRegion(const BoundaryParticles& boundary, const Vec3& flow_velocity,
                  double region_length, double margin) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (std::size_t b = 0; b < boundary.size(); ++b) {
    if (boundary.body[b] == 0) continue;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], boundary.position[b][a]);
      hi[a] = std::max(hi[a], boundary.position[b][a]);
    }
  }
  if (lo.x > hi.x) return {{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}};
  const double speed = norm(flow_velocity);
  const Vec3 shift = speed > 0.0 ? flow_velocity * (region_length / speed) : Vec3{};
  Domain box{lo, hi};
  for (int a = 0; a < 3; ++a) {
    box.min[a] = std::min(lo[a], lo[a] + shift[a]) - margin;
    box.max[a] = std::max(hi[a], hi[a] + shift[a]) + margin;
  }
  return box;
}

double taperWeight(const Domain& region, const Vec3& x, double taper) {
  if (!(taper > 0.0)) return 1.0;
  double weight = 1.0;
  for (int a = 0; a < 2; ++a) {
    const double q = std::min(x[a] - region.min[a], region.max[a] - x[a]) / taper;
    if (q <= 0.0) return 0.0;
    if (q < 1.0) weight *= q * q * (3.0 - 2.0 * q);
  }
  return weight;
}

}  // namespace wake
