#include "synthesis/filament_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace wake {

std::vector<std::uint32_t> sectionParticles(const BoundaryParticles& boundary, std::uint32_t s,
                                            const Vec3& e, double d0) {
  std::vector<std::uint32_t> out;
  const Vec3 xs = boundary.position[s];
  for (std::size_t b = 0; b < boundary.size(); ++b)
    if (boundary.body[b] == boundary.body[s] && std::abs(dot(e, boundary.position[b] - xs)) < d0)
      out.push_back(static_cast<std::uint32_t>(b));
  return out;
}

double sectionSurfaceHeight(std::span<const Vec3> section, const LiquidParticles& liquid,
                            const NeighbourSearch& liquid_grid, NeighbourLists& scratch) {
  liquid_grid.query(section, scratch);
  double top = -std::numeric_limits<double>::infinity();
  scratch.forEachEntry([&](std::uint32_t j) { top = std::max(top, liquid.position[j].z); });
  return top;
}

namespace {

// Two unit vectors spanning the plane with unit normal e.
void planeBasis(const Vec3& e, Vec3& u, Vec3& w) {
  const Vec3 helper = std::abs(e.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
  u = cross(helper, e);
  u = u / norm(u);
  w = cross(e, u);
}

}  // namespace

namespace {

// From points[start], always on to the nearest unvisited point (ties to the lower index).
std::vector<std::size_t> nearestNeighbourChain(std::span<const Vec3> points, std::size_t start) {
  const std::size_t n = points.size();
  std::vector<std::uint8_t> used(n, 0);
  std::vector<std::size_t> order;
  order.reserve(n);
  std::size_t at = start;
  for (std::size_t k = 0; k < n; ++k) {
    order.push_back(at);
    used[at] = 1;
    double best = std::numeric_limits<double>::infinity();
    std::size_t next = n;
    for (std::size_t j = 0; j < n; ++j)
      if (!used[j] && squaredNorm(points[j] - points[at]) < best) {
        best = squaredNorm(points[j] - points[at]);
        next = j;
      }
    if (next == n) break;
    at = next;
  }
  return order;
}

}  // namespace

std::vector<std::size_t> orderPolygon(std::span<const Vec3> points, const Vec3& e,
                                      WakeParameters::Ordering ordering, std::size_t start) {
  const std::size_t n = points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (n < 3) return order;
  if (ordering == WakeParameters::Ordering::kAngle) {
    Vec3 c{};
    for (const Vec3& p : points) c += p;
    c = c / static_cast<double>(n);
    Vec3 u, w;
    planeBasis(e, u, w);
    std::vector<double> angle(n);
    for (std::size_t k = 0; k < n; ++k)
      angle[k] = std::atan2(dot(w, points[k] - c), dot(u, points[k] - c));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return angle[a] < angle[b]; });
    return order;
  }
  if (start >= n) throw std::invalid_argument("orderPolygon: start is not a point index");
  // Started in the middle of an open arc (a section cut by the free surface), a chain runs to
  // one end of the arc, jumps across the gap to the other end and walks back towards the start:
  // the polygon would double back along the wall. The point after the chain's longest jump is an
  // end of the arc (or of one of several pieces); chaining again from there walks the arc in
  // one go. On a closed loop the second chain is as good as the first.
  const std::vector<std::size_t> first = nearestNeighbourChain(points, start);
  std::size_t after_jump = first.front();
  double longest = -1.0;
  for (std::size_t k = 0; k + 1 < first.size(); ++k) {
    const double d = squaredNorm(points[first[k + 1]] - points[first[k]]);
    if (d > longest) longest = d, after_jump = first[k + 1];
  }
  return nearestNeighbourChain(points, after_jump);
}

bool orientPolygon(std::vector<Vec3>& nodes, std::size_t k, const Vec3& direction) {
  const std::size_t n = nodes.size();
  if (n < 3) throw std::invalid_argument("orientPolygon: a polygon needs 3 nodes or more");
  const Vec3 tangent = nodes[(k + 1) % n] - nodes[(k + n - 1) % n];
  if (dot(tangent, direction) >= 0.0) return false;
  std::reverse(nodes.begin(), nodes.end());
  return true;
}

std::vector<Vec3> decimatePolygon(std::span<const Vec3> nodes, std::size_t start, double spacing) {
  const std::size_t n = nodes.size();
  if (n < 4) return {nodes.begin(), nodes.end()};
  std::vector<Vec3> out{nodes[start]};
  std::size_t last = start;  // index of the last kept node
  std::size_t k = 1;         // offset of the next candidate from start
  while (k < n) {
    std::size_t next = k;  // always advance by at least one node
    while (next + 1 < n &&
           squaredNorm(nodes[(start + next + 1) % n] - nodes[last]) <= spacing * spacing)
      ++next;
    last = (start + next) % n;
    out.push_back(nodes[last]);
    k = next + 1;
  }
  // The closing segment back to nodes[start] may now be very short; drop the last node if the
  // segment before it could reach nodes[start] within spacing.
  if (out.size() > 3 && squaredNorm(out.front() - out[out.size() - 2]) <= spacing * spacing)
    out.pop_back();
  return out;
}

std::size_t nearestNode(std::span<const Vec3> nodes, const Vec3& x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < nodes.size(); ++k)
    if (squaredNorm(nodes[k] - x) < squaredNorm(nodes[best] - x)) best = k;
  return best;
}

}  // namespace wake
