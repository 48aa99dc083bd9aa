#include "core/neighbour_search.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/morton.h"
#include "core/radius_scan.h"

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
  markOccupiedNeighbourhoods();
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  sorted_z_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < ni; ++k) {
    const Vec3& x = points[sorted_index_[k]];
    sorted_x_[k] = x.x;
    sorted_y_[k] = x.y;
    sorted_z_[k] = x.z;
  }
}

void NeighbourSearch::markOccupiedNeighbourhoods() {
  // Occupancy per linear cell, then a separable dilation by one cell along x, y and z. The y and
  // z passes OR whole rows, which the compiler vectorises, instead of 27 writes per occupied cell.
  const std::size_t cells = zrank_of_cell_.size();
  const auto nx = static_cast<std::size_t>(dims_[0]), ny = static_cast<std::size_t>(dims_[1]),
             nz = static_cast<std::size_t>(dims_[2]);
  std::vector<std::uint8_t>& a = occupied_near_;
  std::vector<std::uint8_t>& b = dilate_scratch_;
  a.resize(cells);
  b.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const std::uint32_t r = zrank_of_cell_[c];
    b[c] = cell_start_[r + 1] > cell_start_[r] ? 1 : 0;
  }
  for (std::size_t row = 0; row < cells; row += nx) {  // along x: b -> a
    const std::uint8_t* in = b.data() + row;
    std::uint8_t* out = a.data() + row;
    for (std::size_t x = 0; x < nx; ++x)
      out[x] = in[x] | (x > 0 ? in[x - 1] : 0) | (x + 1 < nx ? in[x + 1] : 0);
  }
  // Along y (a -> b) and then z (b -> a): row `row` ORed with the rows `step` before and after.
  auto dilateRows = [&](const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out,
                        std::size_t step, std::size_t count) {
    for (std::size_t row = 0; row < cells; row += nx) {
      const std::size_t along = (row / step) % count;  // once per row of nx cells
      const std::uint8_t* mid = in.data() + row;
      const std::uint8_t* before = along > 0 ? mid - step : mid;
      const std::uint8_t* after = along + 1 < count ? mid + step : mid;
      std::uint8_t* dst = out.data() + row;
      for (std::size_t x = 0; x < nx; ++x) dst[x] = mid[x] | before[x] | after[x];
    }
  };
  dilateRows(a, b, nx, ny);
  dilateRows(b, a, nx * ny, nz);
}

void NeighbourSearch::adoptZOrder() {
  std::iota(sorted_index_.begin(), sorted_index_.end(), 0u);
}

// The points of the 3x3x3 block of cells around one cell, copied out in the order the lists give
// them (cell rows by z, then y, then x; sorted order within a cell). Consecutive queries mostly
// fall in the same cell (the liquid's arrays are kept in the grid's Z-order; about 6 in a row on
// the dam breaks), so one copy serves several queries and each query is a single contiguous
// vector scan instead of about 12 short ones with their set-up and pruning tests (dam break 60 K:
// neighbour search 5.7 -> 4.1 ms, docs/performance.md). Queries in no particular order (wake
// elements' sample points) gather a block for nearly every query and scan all 27 cells.
struct NeighbourSearch::CandidateBlock {
  int cell = -1;           // linear index of the cell the block is gathered around, -1: none yet
  std::uint32_t size = 0;  // points in the block; the arrays only grow, so no fill on reuse
  std::vector<double> x, y, z;
  std::vector<std::uint32_t> index;
  radius_scan::SortedPoints view() const { return {x.data(), y.data(), z.data(), index.data()}; }
};

void NeighbourSearch::gatherBlock(const std::array<int, 3>& c, int cell,
                                  CandidateBlock& block) const {
  // The block's runs of sorted slots: up to 27 cells, fewer where consecutive in Z-order.
  std::array<std::uint32_t, 27> run_begin, run_end;
  int runs = 0;
  std::uint32_t total = 0;
  std::array<int, 3> lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = c[a] > 0 ? -1 : 0;
    hi[a] = c[a] < dims_[a] - 1 ? 1 : 0;
  }
  for (int dz = lo[2]; dz <= hi[2]; ++dz) {
    for (int dy = lo[1]; dy <= hi[1]; ++dy) {
      const int row = c[0] + dims_[0] * (c[1] + dy + dims_[1] * (c[2] + dz));
      for (int x = lo[0]; x <= hi[0]; ++x) {
        // Cells x and x+1 are often consecutive in Z-order (x even): one run.
        std::uint32_t rank = zrank_of_cell_[row + x];
        const std::uint32_t begin = cell_start_[rank];
        while (x < hi[0] && zrank_of_cell_[row + x + 1] == rank + 1) ++x, ++rank;
        const std::uint32_t end = cell_start_[rank + 1];
        if (end == begin) continue;
        run_begin[runs] = begin;
        run_end[runs++] = end;
        total += end - begin;
      }
    }
  }
  if (block.index.size() < total) {
    block.x.resize(total);
    block.y.resize(total);
    block.z.resize(total);
    block.index.resize(total);
  }
  double *bx = block.x.data(), *by = block.y.data(), *bz = block.z.data();
  std::uint32_t* bi = block.index.data();
  std::uint32_t k = 0;
  for (int r = 0; r < runs; ++r) {
    const std::uint32_t j0 = run_begin[r], len = run_end[r] - j0;
#ifdef WAKE_RADIUS_SCAN_AVX512
    // Runs are short (8-16 points): masked 8-wide copies instead of scalar loops or memcpy calls
    // (perf on the 240 K dam break, 2 threads: the gather at 11 % of the run with scalar loops,
    // 9 % with these).
    for (std::uint32_t o = 0; o < len; o += 8) {
      const __mmask8 m = radius_scan::laneMask8(len - o);
      _mm512_mask_storeu_pd(bx + k + o, m, _mm512_maskz_loadu_pd(m, sorted_x_.data() + j0 + o));
      _mm512_mask_storeu_pd(by + k + o, m, _mm512_maskz_loadu_pd(m, sorted_y_.data() + j0 + o));
      _mm512_mask_storeu_pd(bz + k + o, m, _mm512_maskz_loadu_pd(m, sorted_z_.data() + j0 + o));
      _mm256_mask_storeu_epi32(bi + k + o, m,
                               _mm256_maskz_loadu_epi32(m, sorted_index_.data() + j0 + o));
    }
#else
    for (std::uint32_t o = 0; o < len; ++o) {
      bx[k + o] = sorted_x_[j0 + o];
      by[k + o] = sorted_y_[j0 + o];
      bz[k + o] = sorted_z_[j0 + o];
      bi[k + o] = sorted_index_[j0 + o];
    }
#endif
    k += len;
  }
  block.cell = cell;
  block.size = total;
}

void NeighbourSearch::queryOne(const Vec3& q, CandidateBlock& block,
                               std::vector<std::uint32_t>& buf, std::size_t& count) const {
  std::array<int, 3> c;
  const int cell = linearCell(q, c);
  if (!occupied_near_[cell]) return;
  // Every point of the block is tested: the cells that cannot hold a neighbour of q (about 6 of
  // 27 for cells of edge h) add no entries, so the list is the same as with pruning, and a
  // contiguous scan of them costs less than deciding which to skip.
  if (cell != block.cell) gatherBlock(c, cell, block);
  const std::uint32_t size = block.size;
  const std::size_t need = count + size + radius_scan::kSlack;
  // A quarter of room, not a doubling: the buffer is kept between calls, so its room is paid for
  // as long as the run lasts (4 M particles: a doubled list was 50-70 B per particle of room).
  // (reserve first: resize alone would double the capacity.)
  if (need > buf.size()) {
    const std::size_t room = std::max<std::size_t>(need + need / 4, 4096);
    buf.reserve(room);
    buf.resize(room);
  }
  count = radius_scan::appendWithin(block.view(), 0, size, q.x, q.y, q.z, radius_ * radius_,
                                    buf.data(), count);
}

void NeighbourSearch::query(std::span<const Vec3> queries, NeighbourLists& out) const {
  const std::size_t n = queries.size();
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;
  const auto max_threads = static_cast<std::size_t>(omp_get_max_threads());
  // One part per thread, each written into that part's kept buffer: nothing is copied after the
  // scan, and only the offsets of threads 1.. are shifted to the concatenation's positions.
  std::size_t nt_used = 1;
  std::vector<std::size_t> start(max_threads + 1, 0);
  if (out.parts.size() < max_threads) out.parts.resize(max_threads);
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
    NeighbourLists::Part& part = out.parts[t];
    part.first_query = begin;
    std::size_t count = 0;
    CandidateBlock block;
    for (std::size_t i = begin; i < end; ++i) {
      queryOne(queries[i], block, part.buffer, count);
      out.offsets[i + 1] = static_cast<std::uint32_t>(count);
    }
    start[t + 1] = count;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t k = 0; k < nt; ++k) start[k + 1] += start[k];
      nt_used = nt;
    }
    part.first_pair = start[t];
    if (t > 0) {
      const auto shift = static_cast<std::uint32_t>(start[t]);
      for (std::size_t i = begin; i < end; ++i) out.offsets[i + 1] += shift;
    }
  }
  if (start[nt_used] > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("neighbour lists hold more than 2^32 pairs in one query (" +
                            std::to_string(start[nt_used]) + "): the 32-bit offsets cannot");
  // Parts beyond this call's thread count (a call with fewer threads than an earlier one) go, so
  // that of() never finds a stale part; their buffers are released with them.
  out.parts.resize(nt_used);
}

std::size_t NeighbourSearch::bytes() const {
  auto held = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return held(zrank_of_cell_) + held(cell_start_) + held(sorted_index_) + held(sorted_x_) +
         held(sorted_y_) + held(sorted_z_) + held(occupied_near_) + held(dilate_scratch_) +
         held(point_rank_);
}

}  // namespace wake
