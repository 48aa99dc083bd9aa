// Uniform-grid fixed-radius neighbour search with cells ordered by Z-order (Ihmsen et al. 2011).
//
// The grid covers an axis-aligned box with cubic cells of edge >= radius; points outside the box
// are clamped into its border cells, so they are still found (the runner reports them as faults
// separately). build() counting-sorts the points by the Z-order rank of their cell and keeps a
// copy of the positions in that order, so the distance tests in query() read contiguous memory.
// The sorted order doubles as the permutation the simulation uses to re-sort its particle arrays.
//
// Results are deterministic and independent of the thread count: each query's neighbours are
// listed cell by cell in a fixed order, and within a cell in sorted-point order.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/neighbour_lists.h"
#include "core/vec3.h"

namespace wake {

class NeighbourSearch {
 public:
  // domain_min/max in m; radius in m (> 0). Throws std::invalid_argument on an empty box or a
  // grid of more than 2^27 cells.
  NeighbourSearch(const Vec3& domain_min, const Vec3& domain_max, double radius);

  double radius() const { return radius_; }
  std::array<int, 3> cellCounts() const { return dims_; }

  // Bins `points` (N positions, m). Must be called before query() and again after points move.
  void build(std::span<const Vec3> points);

  // For every query position, the indices of built points with |x_q - x_p| < radius (strict),
  // the query itself included when it is one of the points. Offsets are 32-bit: at most 2^32
  // pairs in one call (about 10^8 particles at 40 neighbours each).
  void query(std::span<const Vec3> queries, NeighbourLists& out) const;

  // Point indices in Z-order of their cells (a permutation of 0..N-1 from the last build()).
  std::span<const std::uint32_t> zOrder() const { return sorted_index_; }

  // Call after the caller has re-ordered its point arrays by zOrder(): point k is now the one
  // that sits in sorted slot k, so the grid stays valid without another build().
  void adoptZOrder();

  std::size_t pointCount() const { return sorted_index_.size(); }

 private:
  int linearCell(const Vec3& x, std::array<int, 3>& c) const;
  // Appends the neighbours of q to buf[count..), growing buf as needed, and advances count.
  void queryOne(const Vec3& q, std::vector<std::uint32_t>& buf, std::size_t& count) const;

  Vec3 origin_;
  double radius_;
  double inv_cell_;
  std::array<int, 3> dims_{};
  std::vector<std::uint32_t> zrank_of_cell_;  // linear cell index -> rank in Z-order
  std::vector<std::uint32_t> cell_start_;     // Z-order rank -> first sorted point, size cells+1
  std::vector<std::uint32_t> sorted_index_;   // sorted slot -> point index
  std::vector<Vec3> sorted_points_;           // positions in sorted order
  std::vector<std::uint32_t> point_rank_;     // scratch: cell rank of each point
};

}  // namespace wake
