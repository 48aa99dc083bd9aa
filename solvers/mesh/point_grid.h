// Fixed-radius neighbour queries over a static point set, for the samplers in this folder
// (the liquid uses core/neighbour_search). Points are bucketed in cubic cells whose keys are kept
// sorted, so memory is O(N) however sparse a surface sample is in its bounding box.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec3.h"

namespace wake {

class PointGrid {
 public:
  // Keeps a reference to `points` (metres), which must outlive the grid and not change.
  // cell_size (metres, > 0) should be about the largest query radius.
  PointGrid(const std::vector<Vec3>& points, double cell_size);

  // Calls f(index, squared_distance) for every point within `radius` of p (p itself included
  // if it is one of the points). Cost grows with (radius / cell_size)^3.
  template <class F>
  void forEachWithin(const Vec3& p, double radius, F&& f) const {
    const std::int64_t reach = static_cast<std::int64_t>(std::ceil(radius / cell_size_));
    const std::array<std::int64_t, 3> c = cellOf(p);
    const double r2 = radius * radius;
    for (std::int64_t dz = -reach; dz <= reach; ++dz) {
      for (std::int64_t dy = -reach; dy <= reach; ++dy) {
        const auto [begin, end] = rowRange(c[0] - reach, c[0] + reach, c[1] + dy, c[2] + dz);
        for (std::size_t k = begin; k < end; ++k) {
          const std::size_t i = order_[k];
          const double d2 = squaredNorm((*points_)[i] - p);
          if (d2 <= r2) f(i, d2);
        }
      }
    }
  }

 private:
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const;
  std::uint64_t keyOf(const std::array<std::int64_t, 3>& cell) const;
  // Slots in order_ of the cells x0..x1 of row (y, z): their keys are consecutive.
  std::pair<std::size_t, std::size_t> rowRange(std::int64_t x0, std::int64_t x1, std::int64_t y,
                                               std::int64_t z) const;

  const std::vector<Vec3>* points_;
  double cell_size_;
  Vec3 origin_;
  std::array<std::int64_t, 3> dims_{};
  std::vector<std::uint64_t> keys_;  // sorted cell key of order_[k]
  std::vector<std::size_t> order_;   // point indices sorted by cell key
};

// Distance (metres) from each point to its nearest other point; +infinity for a lone point.
// `hint` is a typical spacing, used as the first search radius (doubled until a neighbour is
// found).
std::vector<double> nearestNeighbourDistances(const std::vector<Vec3>& points, double hint);

}  // namespace wake
