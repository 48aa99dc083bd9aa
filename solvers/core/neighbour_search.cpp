#include "core/neighbour_search.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/morton.h"

namespace wake {

NeighbourSearch::NeighbourSearch(const Vec3& domain_min, const Vec3& domain_max, double radius)
    : origin_(domain_min), radius_(radius), inv_cell_(1.0 / radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("neighbour search radius must be > 0");
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    const double extent = domain_max[a] - domain_min[a];
    if (!(extent > 0.0)) throw std::invalid_argument("neighbour search box is empty on an axis");
    dims_[a] = std::max(1, static_cast<int>(std::ceil(extent * inv_cell_)));
    cells *= static_cast<std::size_t>(dims_[a]);
  }
  if (cells > (std::size_t{1} << 27)) {
    throw std::invalid_argument("neighbour grid would have " + std::to_string(cells) +
                                " cells (limit 2^27): domain too large for the kernel radius");
  }
  // Rank every cell by its Morton code once; build() then counting-sorts by rank, which lays the
  // particles out in Z-order without sorting keys each step.
  std::vector<std::uint64_t> code(cells);
  for (int z = 0; z < dims_[2]; ++z)
    for (int y = 0; y < dims_[1]; ++y)
      for (int x = 0; x < dims_[0]; ++x)
        code[x + dims_[0] * (y + static_cast<std::size_t>(dims_[1]) * z)] =
            mortonCode(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                       static_cast<std::uint32_t>(z));
  std::vector<std::uint32_t> by_code(cells);
  std::iota(by_code.begin(), by_code.end(), 0u);
  std::sort(by_code.begin(), by_code.end(),
            [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  zrank_of_cell_.resize(cells);
  for (std::size_t r = 0; r < cells; ++r)
    zrank_of_cell_[by_code[r]] = static_cast<std::uint32_t>(r);
}

int NeighbourSearch::linearCell(const Vec3& x, std::array<int, 3>& c) const {
  for (int a = 0; a < 3; ++a) {
    const double f = (x[a] - origin_[a]) * inv_cell_;
    // Clamping keeps points outside the box (or NaN) in border cells; neighbours stay exact
    // because clamping never moves two cells more than one apart.
    int ci = f >= 0.0 ? static_cast<int>(f) : 0;
    c[a] = std::min(ci, dims_[a] - 1);
  }
  return c[0] + dims_[0] * (c[1] + dims_[1] * c[2]);
}

void NeighbourSearch::build(std::span<const Vec3> points) {
  const std::size_t n = points.size();
  point_rank_.resize(n);
  const auto ni = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < ni; ++i) {
    std::array<int, 3> c;
    point_rank_[i] = zrank_of_cell_[linearCell(points[i], c)];
  }
  cell_start_.assign(zrank_of_cell_.size() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[point_rank_[i] + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  sorted_index_.resize(n);
  // Stable scatter: within a cell, points keep their input order (deterministic results).
  std::vector<std::uint32_t> cursor(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    sorted_index_[cursor[point_rank_[i]]++] = static_cast<std::uint32_t>(i);
  sorted_points_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < ni; ++k) sorted_points_[k] = points[sorted_index_[k]];
}

void NeighbourSearch::adoptZOrder() {
  std::iota(sorted_index_.begin(), sorted_index_.end(), 0u);
}

void NeighbourSearch::queryOne(const Vec3& q, std::vector<std::uint32_t>& buf,
                               std::size_t& count) const {
  std::array<int, 3> c;
  linearCell(q, c);
  // Squared gap, in cell edges (= radius), between q and the cells at offset -1, 0, +1 on each
  // axis. A cell whose gap reaches the radius cannot hold a neighbour and is skipped: with cells
  // of edge h this leaves ~21 of the 27 cells on average. Points clamped into border cells lie
  // beyond them, on the far side from q, so the gaps stay lower bounds; the 1e-6 margin covers
  // the rounding of the cell coordinates.
  std::array<std::array<double, 3>, 3> gap2;
  std::array<int, 3> lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double f = (q[a] - origin_[a]) * inv_cell_;
    const double below = std::max(f - c[a], 0.0), above = std::max(c[a] + 1 - f, 0.0);
    gap2[a] = {below * below, 0.0, above * above};
    lo[a] = c[a] > 0 ? -1 : 0;
    hi[a] = c[a] < dims_[a] - 1 ? 1 : 0;
  }
  constexpr double kReach = 1.0 + 1e-6;
  const double r2 = radius_ * radius_;
  for (int dz = lo[2]; dz <= hi[2]; ++dz) {
    for (int dy = lo[1]; dy <= hi[1]; ++dy) {
      const double gyz = gap2[2][dz + 1] + gap2[1][dy + 1];
      if (gyz >= kReach) continue;
      const int xa = lo[0] < 0 && gyz + gap2[0][0] < kReach ? -1 : 0;
      const int xb = hi[0] > 0 && gyz + gap2[0][2] < kReach ? 1 : 0;
      const int row = c[0] + dims_[0] * (c[1] + dy + dims_[1] * (c[2] + dz));
      for (int x = xa; x <= xb; ++x) {
        // Cells x and x+1 are often consecutive in Z-order (x even): scan them as one range.
        std::uint32_t rank = zrank_of_cell_[row + x];
        const std::uint32_t begin = cell_start_[rank];
        while (x < xb && zrank_of_cell_[row + x + 1] == rank + 1) ++x, ++rank;
        const std::uint32_t end = cell_start_[rank + 1];
        if (count + (end - begin) > buf.size())
          buf.resize(std::max(2 * buf.size(), count + (end - begin)));
        // Branch-free append: write every candidate, advance only past the neighbours. The
        // test is ~15 % true in no predictable pattern, so a branch would mispredict often.
        std::uint32_t* dst = buf.data();
        for (std::uint32_t k = begin; k < end; ++k) {
          dst[count] = sorted_index_[k];
          count += squaredNorm(sorted_points_[k] - q) < r2 ? 1 : 0;
        }
      }
    }
  }
}

void NeighbourSearch::query(std::span<const Vec3> queries, NeighbourLists& out) const {
  const std::size_t n = queries.size();
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;
  const auto max_threads = static_cast<std::size_t>(omp_get_max_threads());
  // Thread 0 writes straight into out.indices and the others into kept buffers, so no pages are
  // faulted in anew each call and only threads 1.. copy their part.
  out.scratch.resize(max_threads);
  std::vector<std::size_t> start(max_threads + 1, 0);
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
    std::vector<std::uint32_t>& buf = t == 0 ? out.indices : out.scratch[t];
    // Buffers only grow (queryOne doubles them), so steady state writes no zero fill: thread 0's
    // ends each call at the total size, which covers its share next time.
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      queryOne(queries[i], buf, count);
      out.offsets[i + 1] = static_cast<std::uint32_t>(count);
    }
    start[t + 1] = count;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t k = 0; k < nt; ++k) start[k + 1] += start[k];
      out.indices.resize(start[nt]);
    }
    if (t > 0) {
      const auto shift = static_cast<std::uint32_t>(start[t]);
      for (std::size_t i = begin; i < end; ++i) out.offsets[i + 1] += shift;
      std::copy(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(start[t + 1] - start[t]),
                out.indices.begin() + static_cast<std::ptrdiff_t>(start[t]));
    }
  }
}

}  // namespace wake
