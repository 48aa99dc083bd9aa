#include "synthesis/solid_constraint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/neighbour_lists.h"
#include "core/neighbour_search.h"

namespace wake {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Domain boundsOf(std::span<const Vec3> points, double pad) {
  Domain box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], p[a] - pad);
      box.max[a] = std::max(box.max[a], p[a] + pad);
    }
  return box;
}

// Twice the samples' median nearest-neighbour distance, at most `cap`: every point on or just
// behind a sampled face then has a sample within reach.
double reachOf(std::span<const Vec3> samples, double cap) {
  if (samples.size() < 2) return cap;
  const Domain box = boundsOf(samples, cap);
  NeighbourSearch grid(box.min, box.max, cap);
  grid.build(samples);
  NeighbourLists lists;
  grid.query(samples, lists);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    double d2 = kInf;
    for (const std::uint32_t j : lists.of(i))
      if (j != i) d2 = std::min(d2, squaredNorm(samples[i] - samples[j]));
    if (d2 < kInf) nearest.push_back(std::sqrt(d2));
  }
  if (nearest.empty()) return cap;
  const auto mid = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), mid, nearest.end());
  return std::min(cap, 2.0 * *mid);
}

}  // namespace

void SolidConstraint::build(const SimulationState& state) {
  const BoundaryParticles& b = state.boundary;
  // Obstacles in slot order: each one's slots are contiguous (scene_builder appends them).
  std::vector<Vec3> all;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.body[i] == 0) continue;
    all.push_back(b.position[i]);
    if (bodies_.empty() || b.body[i] != b.body[bodies_.back().first_slot])
      bodies_.push_back({i, {}, {}, {}, {}});
    bodies_.back().reference.push_back(b.position[i]);
  }
  if (all.empty()) return;
  reach_ = reachOf(all, state.sph.spacing);
  voxel_ = 0.5 * reach_;
  for (Body& body : bodies_) {
    for (const MovingBody& m : state.moving_bodies)
      if (m.first == body.first_slot && m.reference.size() == body.reference.size())
        body.reference = m.reference;
    const Domain box = boundsOf(body.reference, reach_ + voxel_);
    body.origin = box.min;
    std::vector<Vec3> centres;
    for (int a = 0; a < 3; ++a)
      body.dims[a] = std::max(1, static_cast<int>(std::ceil((box.max[a] - box.min[a]) / voxel_)));
    for (int k = 0; k < body.dims[2]; ++k)
      for (int j = 0; j < body.dims[1]; ++j)
        for (int i = 0; i < body.dims[0]; ++i)
          centres.push_back(box.min + Vec3{i + 0.5, j + 0.5, k + 0.5} * voxel_);
    // A point in a voxel is at most half a voxel diagonal from its centre: search that far
    // beyond the reach so that the centre's list holds every sample the point could use.
    NeighbourSearch grid(box.min, box.max, reach_ + 0.5 * std::sqrt(3.0) * voxel_);
    grid.build(body.reference);
    NeighbourLists lists;
    grid.query(centres, lists);
    body.nearest.assign(centres.size(), -1);
    for (std::size_t v = 0; v < centres.size(); ++v) {
      double d2 = kInf;
      for (const std::uint32_t s : lists.of(v)) {
        const double e2 = squaredNorm(centres[v] - body.reference[s]);
        if (e2 < d2) d2 = e2, body.nearest[v] = static_cast<std::int32_t>(s);
      }
    }
  }
}

std::size_t SolidConstraint::apply(std::span<Vec3> points, const SimulationState& state,
                                   std::span<std::uint8_t> moved_flags) {
  if (!moved_flags.empty() && moved_flags.size() != points.size())
    throw std::invalid_argument("SolidConstraint::apply: one moved flag per point needed");
  if (!built_) {
    build(state);
    built_ = true;
  }
  const BoundaryParticles& b = state.boundary;
  // Each obstacle's translation from its reference placement, read off its first sample.
  std::vector<Vec3> shift(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    shift[k] = b.position[bodies_[k].first_slot] - bodies_[k].reference[0];
  const Domain& walls = state.tank_interior;
  const double inv_voxel = voxel_ > 0.0 ? 1.0 / voxel_ : 0.0, reach2 = reach_ * reach_;
  const auto m = static_cast<std::ptrdiff_t>(points.size());
  std::size_t moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved) if (m > 4096)
  for (std::ptrdiff_t q = 0; q < m; ++q) {
    Vec3 x = points[q];
    bool changed = false;
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Body& body = bodies_[k];
      const Vec3 r = x - shift[k];
      std::array<int, 3> v;
      bool inside = true;
      for (int a = 0; a < 3 && inside; ++a) {
        const double f = (r[a] - body.origin[a]) * inv_voxel;
        inside = f >= 0.0 && f < body.dims[a];
        v[a] = inside ? static_cast<int>(f) : 0;
      }
      if (!inside) continue;
      const std::int32_t s = body.nearest[v[0] + body.dims[0] * (v[1] + body.dims[1] * v[2])];
      if (s < 0 || squaredNorm(r - body.reference[s]) > reach2) continue;
      const Vec3& n = b.normal[body.first_slot + static_cast<std::size_t>(s)];
      const double depth = -dot(r - body.reference[s], n);
      if (depth > 0.0) x += n * depth, changed = true;
    }
    // The walls last: an obstacle standing on the floor has faces against it (a cylinder's bottom
    // cap) whose normals point into the floor; the clamp returns such points onto the floor.
    const Vec3 c{std::clamp(x.x, walls.min.x, walls.max.x),
                 std::clamp(x.y, walls.min.y, walls.max.y),
                 std::clamp(x.z, walls.min.z, walls.max.z)};
    if (c.x != x.x || c.y != x.y || c.z != x.z) x = c, changed = true;
    if (changed) {
      points[q] = x;
      ++moved;
    }
    if (!moved_flags.empty()) moved_flags[q] = changed ? 1 : 0;
  }
  return moved;
}

}  // namespace wake
