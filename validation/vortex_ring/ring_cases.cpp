#include "ring_cases.h"

#include <algorithm>
#include <cmath>

#include "ring_exact.h"
#include "vortex/vortex_ring.h"

namespace wake::ring_cases {

FilamentSet makeRing(const RingCase& c) {
  FilamentSet set;
  set.add(sampleRing({}, c.radius, c.segments), c.circulation, c.core_radius);
  return set;
}

std::vector<Vec3> axisPoints(double radius) {
  constexpr int kHalf = 64;
  std::vector<Vec3> points;
  for (int k = -kHalf; k <= kHalf; ++k) points.push_back({0.0, 0.0, 2.0 * radius * k / kHalf});
  return points;
}

double axisError(const RingCase& c) {
  const FilamentSet ring = makeRing(c);
  const std::vector<Vec3> points = axisPoints(c.radius);
  std::vector<Vec3> u(points.size());
  inducedVelocity(ring, points, u, c.options);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double exact = ring_exact::axialVelocityRosenheadMoore(c.circulation, c.radius,
                                                                 points[i].z, c.core_radius);
    worst = std::max(worst, norm(u[i] - Vec3{0.0, 0.0, exact}) / exact);
  }
  return worst;
}

double nodeSpeed(const RingCase& c) {
  const FilamentSet ring = makeRing(c);
  std::vector<Vec3> u(ring.nodeCount());
  inducedVelocity(ring, ring.nodes(), u, c.options);
  double sum = 0.0;
  for (const Vec3& v : u) sum += v.z;
  return sum / static_cast<double>(u.size());
}

}  // namespace wake::ring_cases
