#include "vortex/vortex_ring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace wake {

std::vector<Vec3> sampleRing(const Vec3& centre, double radius, std::size_t node_count,
                             double phase) {
  if (node_count < 3) throw std::invalid_argument("sampleRing: need at least 3 nodes");
  std::vector<Vec3> nodes(node_count);
  const double step = 2.0 * std::numbers::pi / static_cast<double>(node_count);
  for (std::size_t k = 0; k < node_count; ++k) {
    const double angle = step * static_cast<double>(k) + phase;
    nodes[k] = centre + Vec3{radius * std::cos(angle), radius * std::sin(angle), 0.0};
  }
  return nodes;
}

RingShape measureRing(std::span<const Vec3> nodes) {
  if (nodes.empty()) throw std::invalid_argument("measureRing: no nodes");
  Vec3 sum;
  for (const Vec3& p : nodes) sum += p;
  RingShape shape{sum / static_cast<double>(nodes.size()), 0.0,
                  std::numeric_limits<double>::infinity(), 0.0};
  for (const Vec3& p : nodes) {
    const double r = norm(p - shape.centroid);
    shape.mean_radius += r;
    shape.min_radius = std::min(shape.min_radius, r);
    shape.max_radius = std::max(shape.max_radius, r);
  }
  shape.mean_radius /= static_cast<double>(nodes.size());
  return shape;
}

}  // namespace wake
