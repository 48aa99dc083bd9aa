#include "vortex/vortex_tree.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/morton.h"
#include "vortex/summation_workspace.h"

namespace wake::detail {
namespace {

// Leaves hold at most this many elements (unless their centres share one Morton key): small enough
// that a near leaf costs little more than the cell expansion it replaces (a multipole term costs
// about four direct terms), large enough to keep the tree shallow.
constexpr std::size_t kLeafSize = 16;
constexpr std::size_t kTargetTile = 64;
using Tile = PointTile<kTargetTile>;

// Expansion coefficients of one cell, pre-scaled for the evaluation (see addMultipole).
struct CellExpansion {
  double cx = 0, cy = 0, cz = 0;   // expansion centre c, m
  double delta2 = 0;               // |alpha|-weighted mean delta^2 of the cell's elements, m^2
  std::array<double, 3> m0{};      // sum alpha
  std::array<double, 9> m1x3{};    // 3 M1[k][b], row-major
  std::array<double, 3> trx15{};   // -1.5 tr_k, tr_k = sum_b M2[k][b][b]
  std::array<double, 18> m2x75{};  // 7.5 M2[k][(bc)], bc in xx, xy, xz, yy, yz, zz; off-diagonal
                                   // entries doubled so that Q_k is one dot product
  std::array<double, 3> m1a{};     // -eps_ika M1[k][a]
  std::array<double, 9> nx3{};     // -3 N[i][c], N[i][c] = eps_ika M2[k][a][c]
};

struct Cell {
  std::uint32_t begin = 0, end = 0;  // element range in the tree's order
  std::int32_t child[2] = {-1, -1};  // -1 for a leaf
  double radius = 0;                 // r_c, m
  CellExpansion e;
};

Vec3 centreOf(const PackedSegment& s, bool exact) {
  const Vec3 a{s.ax, s.ay, s.az};
  return exact ? a + 0.5 * Vec3{s.tx, s.ty, s.tz} : a;
}

// Raw moments of a cell about its centre c: M0 = sum alpha, M1[k][b] = sum alpha_k s_b,
// M2[k][b][q] = sum alpha_k (s_b s_q + [exact] t_b t_q / 12), s = y - c.
struct RawMoments {
  double m0[3] = {};
  double m1[3][3] = {};
  double m2[3][3][3] = {};
  double weight = 0, weighted_delta2 = 0;  // sum |alpha|, sum |alpha| delta^2
};

void addElements(std::span<const PackedSegment> el, bool exact, const Vec3& c, RawMoments& m) {
  // Accumulated in locals (the compiler cannot keep m's members in registers across the loop:
  // they might alias the elements) over the 6 distinct (b, q) pairs of the symmetric M2.
  double m0[3] = {}, m1[3][3] = {}, m2[3][6] = {}, weight = 0, weighted_delta2 = 0;
  constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (const PackedSegment& s : el) {
    const double alpha[3] = {s.coef * s.tx, s.coef * s.ty, s.coef * s.tz};
    const Vec3 d = centreOf(s, exact) - c;
    const double sv[3] = {d.x, d.y, d.z};
    const double t[3] = {s.tx, s.ty, s.tz};
    const double own = exact ? 1.0 / 12.0 : 0.0;
    double ss[6];
    for (int p = 0; p < 6; ++p) {
      const int b = kPairs[p][0], q = kPairs[p][1];
      ss[p] = sv[b] * sv[q] + own * t[b] * t[q];
    }
    const double a = std::sqrt(alpha[0] * alpha[0] + alpha[1] * alpha[1] + alpha[2] * alpha[2]);
    weight += a;
    weighted_delta2 += a * s.delta2;
    for (int k = 0; k < 3; ++k) {
      m0[k] += alpha[k];
      for (int b = 0; b < 3; ++b) m1[k][b] += alpha[k] * sv[b];
      for (int p = 0; p < 6; ++p) m2[k][p] += alpha[k] * ss[p];
    }
  }
  m.weight += weight;
  m.weighted_delta2 += weighted_delta2;
  for (int k = 0; k < 3; ++k) {
    m.m0[k] += m0[k];
    for (int b = 0; b < 3; ++b) m.m1[k][b] += m1[k][b];
    for (int p = 0; p < 6; ++p) {
      const int b = kPairs[p][0], q = kPairs[p][1];
      m.m2[k][b][q] += m2[k][p];
      if (b != q) m.m2[k][q][b] += m2[k][p];
    }
  }
}

// A child's moments moved to the parent's centre, d = c_child - c_parent (s' = s + d):
// M1' = M1 + M0 d, M2' = M2 + M1 (x) d + d (x) M1 + M0 d d (the segments' own t t / 12 moves
// unchanged).
void addTranslated(const RawMoments& child, const Vec3& shift, RawMoments& m) {
  const double d[3] = {shift.x, shift.y, shift.z};
  m.weight += child.weight;
  m.weighted_delta2 += child.weighted_delta2;
  for (int k = 0; k < 3; ++k) {
    m.m0[k] += child.m0[k];
    for (int b = 0; b < 3; ++b) {
      m.m1[k][b] += child.m1[k][b] + child.m0[k] * d[b];
      for (int q = 0; q < 3; ++q)
        m.m2[k][b][q] += child.m2[k][b][q] + child.m1[k][b] * d[q] + child.m1[k][q] * d[b] +
                         child.m0[k] * d[b] * d[q];
    }
  }
}

// The evaluation's pre-scaled coefficients (see addMultipole) from the raw moments.
void finish(const RawMoments& m, const Vec3& c, double fallback_delta2, CellExpansion& e) {
  e.cx = c.x;
  e.cy = c.y;
  e.cz = c.z;
  e.delta2 = m.weight > 0 ? m.weighted_delta2 / m.weight : fallback_delta2;
  for (int k = 0; k < 3; ++k) e.m0[k] = m.m0[k];
  constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int k = 0; k < 3; ++k) {
    for (int b = 0; b < 3; ++b) e.m1x3[3 * k + b] = 3.0 * m.m1[k][b];
    e.trx15[k] = -1.5 * (m.m2[k][0][0] + m.m2[k][1][1] + m.m2[k][2][2]);
    for (int p = 0; p < 6; ++p) {
      const int b = kPairs[p][0], q = kPairs[p][1];
      e.m2x75[6 * k + p] = 7.5 * m.m2[k][b][q] * (b == q ? 1.0 : 2.0);
    }
  }
  // eps_ika X[k][a] for i = x, y, z: X[y][z] - X[z][y], X[z][x] - X[x][z], X[x][y] - X[y][x].
  constexpr int kCyclic[3][2] = {{1, 2}, {2, 0}, {0, 1}};
  for (int i = 0; i < 3; ++i) {
    const int k = kCyclic[i][0], a = kCyclic[i][1];
    e.m1a[i] = -(m.m1[k][a] - m.m1[a][k]);
    for (int q = 0; q < 3; ++q) e.nx3[3 * i + q] = -3.0 * (m.m2[k][a][q] - m.m2[a][k][q]);
  }
}

// Morton keys of positions in their bounding box, 10 bits per axis, each in the upper half of a
// 64-bit word with the position's index in the lower half, sorted by a stable radix sort
// (three 10-bit passes): ascending key, ties by index. Linear in the count, no comparisons.
constexpr int kKeyBits = 30;

void sortedMortonWords(std::span<const Vec3> positions, std::vector<std::uint64_t>& words,
                       std::vector<std::uint64_t>& other) {
  Vec3 lo = positions[0], hi = positions[0];
  for (const Vec3& p : positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 extent = hi - lo;
  const double size = std::max({extent.x, extent.y, extent.z, 1e-300});
  const double scale = 1023.0 / size;
  const std::size_t n = positions.size();
  words.resize(n);
  other.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (positions[i] - lo) * scale;
    words[i] = mortonCode(static_cast<std::uint32_t>(q.x), static_cast<std::uint32_t>(q.y),
                          static_cast<std::uint32_t>(q.z))
                   << 32 |
               static_cast<std::uint64_t>(i);
  }
  for (int shift = 32; shift < 32 + kKeyBits; shift += 10) {
    std::array<std::size_t, 1025> start{};
    for (const std::uint64_t w : words) ++start[((w >> shift) & 1023u) + 1];
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    for (const std::uint64_t w : words) other[start[(w >> shift) & 1023u]++] = w;
    words.swap(other);
  }
}

// A binary radix tree over the elements sorted by the Morton key of their centres: a cell's
// elements are a contiguous range sharing a key prefix, split where the next key bit changes
// (the midplane of the cell's power-of-two box, axes taken in turn), ranges with one side empty
// skipped. Sorting once and splitting by binary search moves no data during the build; a
// longest-axis median split did the same job 10x slower (unpredictable comparisons).
struct TreeBuffers {
  std::vector<std::uint64_t> words, other;
  std::vector<Vec3> unsorted_centres, centres;
  std::vector<std::uint32_t> keys;
  std::vector<PackedSegment> order;
  std::vector<double> reach;
  std::vector<Cell> cells;
};

class ElementTree {
 public:
  ElementTree(std::span<const PackedSegment> elements, bool exact, TreeBuffers& b)
      : exact_(exact),
        keys_(b.keys),
        order_(b.order),
        centres_(b.centres),
        reach_(b.reach),
        cells_(b.cells) {
    const std::size_t n = elements.size();
    cells_.clear();
    order_.clear();
    if (n == 0) return;
    std::vector<Vec3>& centres = b.unsorted_centres;
    centres.resize(n);
    for (std::size_t j = 0; j < n; ++j) centres[j] = centreOf(elements[j], exact);
    sortedMortonWords(centres, b.words, b.other);
    const std::vector<std::uint64_t>& words = b.words;
    keys_.resize(n);
    order_.resize(n);
    centres_.resize(n);
    reach_.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const auto e = static_cast<std::size_t>(words[j] & 0xffffffffu);
      keys_[j] = static_cast<std::uint32_t>(words[j] >> 32);
      order_[j] = elements[e];
      centres_[j] = centres[e];
      const PackedSegment& s = order_[j];
      reach_[j] = exact ? 0.5 * norm(Vec3{s.tx, s.ty, s.tz}) : 0.0;
    }
    cells_.reserve(n / 4 + 2);
    RawMoments root;
    Vec3 lo, hi;
    build(0, static_cast<std::uint32_t>(n), kKeyBits - 1, root, lo, hi);
  }

  std::span<const PackedSegment> elements() const { return order_; }
  const std::vector<Cell>& cells() const { return cells_; }

 private:
  // Cell over [begin, end), whose keys agree above `bit`. The expansion centre is the centre of
  // the elements' bounding box (lo, hi: of the centres, returned to the parent). Leaves sum
  // their elements' moments and measure their radius; a parent takes its box as the union of
  // its children's, bounds its radius by max_k |c_k - c| + r_k and translates their moments, so
  // each element is touched once, not once per level (the per-level loops over every element
  // were most of the build).
  std::int32_t build(std::uint32_t begin, std::uint32_t end, int bit, RawMoments& moments, Vec3& lo,
                     Vec3& hi) {
    // The first key bit at which the range divides, and where.
    std::uint32_t mid = begin;
    if (end - begin > kLeafSize) {
      for (; bit >= 0; --bit) {
        const auto first_set =
            std::partition_point(keys_.begin() + begin, keys_.begin() + end,
                                 [bit](std::uint32_t k) { return ((k >> bit) & 1u) == 0; });
        mid = static_cast<std::uint32_t>(first_set - keys_.begin());
        if (mid != begin && mid != end) break;
      }
    }
    const bool leaf = end - begin <= kLeafSize || bit < 0;  // bit < 0: coincident keys
    const auto index = static_cast<std::int32_t>(cells_.size());
    cells_.emplace_back();
    cells_[index].begin = begin;
    cells_[index].end = end;
    moments = RawMoments{};
    if (leaf) {
      lo = centres_[begin];
      hi = lo;
      double reach = 0;
      for (std::uint32_t j = begin; j < end; ++j) {
        const Vec3& y = centres_[j];
        lo = {std::min(lo.x, y.x), std::min(lo.y, y.y), std::min(lo.z, y.z)};
        hi = {std::max(hi.x, y.x), std::max(hi.y, y.y), std::max(hi.z, y.z)};
        reach = std::max(reach, reach_[j]);
      }
      const Vec3 c = 0.5 * (lo + hi);
      // r_c >= every element's |y - c| + its reach (one square root per cell).
      double d2 = 0;
      for (std::uint32_t j = begin; j < end; ++j) d2 = std::max(d2, squaredNorm(centres_[j] - c));
      cells_[index].radius = std::sqrt(d2) + reach;
      addElements(std::span<const PackedSegment>(order_).subspan(begin, end - begin), exact_, c,
                  moments);
      finish(moments, c, order_[begin].delta2, cells_[index].e);
      return index;
    }
    RawMoments child[2];
    Vec3 clo[2], chi[2];
    std::int32_t ci[2];
    ci[0] = build(begin, mid, bit - 1, child[0], clo[0], chi[0]);
    ci[1] = build(mid, end, bit - 1, child[1], clo[1], chi[1]);
    lo = {std::min(clo[0].x, clo[1].x), std::min(clo[0].y, clo[1].y), std::min(clo[0].z, clo[1].z)};
    hi = {std::max(chi[0].x, chi[1].x), std::max(chi[0].y, chi[1].y), std::max(chi[0].z, chi[1].z)};
    const Vec3 c = 0.5 * (lo + hi);
    double radius = 0;
    for (int side = 0; side < 2; ++side) {
      const Cell& k = cells_[ci[side]];
      const Vec3 ck{k.e.cx, k.e.cy, k.e.cz};
      radius = std::max(radius, norm(ck - c) + k.radius);
      addTranslated(child[side], ck - c, moments);
    }
    cells_[index].child[0] = ci[0];
    cells_[index].child[1] = ci[1];
    cells_[index].radius = radius;
    finish(moments, c, order_[begin].delta2, cells_[index].e);
    return index;
  }

  bool exact_;
  std::vector<std::uint32_t>& keys_;   // Morton key of each element in tree order
  std::vector<PackedSegment>& order_;  // elements in tree order
  std::vector<Vec3>& centres_;         // their centres (the midpoint), m
  std::vector<double>& reach_;         // half length of an exact segment, else 0, m
  std::vector<Cell>& cells_;
};

// Adds a cell's second-order expansion at every lane:
//   u = P x R - inv3 m1a' - 3 inv5 N R,  P = inv3 M0 + inv5 (3 M1 R - 1.5 tr) + 7.5 inv7 Q,
// R = x - c, inv = (|R|^2 + delta^2)^(-1/2), Q_k = R . M2[k] . R, m1a'_i = eps_ika M1[k][a]
// (the signs and factors are folded into CellExpansion).
void addMultipole(const CellExpansion& e, Tile& tile) {
  const double cx = e.cx, cy = e.cy, cz = e.cz, d2 = e.delta2;
  const std::array<double, 3> m0 = e.m0, tr = e.trx15, m1a = e.m1a;
  const std::array<double, 9> m1 = e.m1x3, nm = e.nx3;
  const std::array<double, 18> m2 = e.m2x75;
#pragma omp simd
  for (std::size_t i = 0; i < kTargetTile; ++i) {
    const double rx = tile.px[i] - cx, ry = tile.py[i] - cy, rz = tile.pz[i] - cz;
    const double inv = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz + d2);
    const double inv2 = inv * inv, inv3 = inv * inv2, inv5 = inv3 * inv2, inv7 = inv5 * inv2;
    const double xx = rx * rx, xy = rx * ry, xz = rx * rz, yy = ry * ry, yz = ry * rz, zz = rz * rz;
    double p[3];
    for (int k = 0; k < 3; ++k) {
      const double m1r = m1[3 * k] * rx + m1[3 * k + 1] * ry + m1[3 * k + 2] * rz;
      const double* q = &m2[6 * k];
      const double qk = q[0] * xx + q[1] * xy + q[2] * xz + q[3] * yy + q[4] * yz + q[5] * zz;
      p[k] = inv3 * m0[k] + inv5 * (m1r + tr[k]) + inv7 * qk;
    }
    const double nrx = nm[0] * rx + nm[1] * ry + nm[2] * rz;
    const double nry = nm[3] * rx + nm[4] * ry + nm[5] * rz;
    const double nrz = nm[6] * rx + nm[7] * ry + nm[8] * rz;
    tile.ux[i] += p[1] * rz - p[2] * ry + inv3 * m1a[0] + inv5 * nrx;
    tile.uy[i] += p[2] * rx - p[0] * rz + inv3 * m1a[1] + inv5 * nry;
    tile.uz[i] += p[0] * ry - p[1] * rx + inv3 * m1a[2] + inv5 * nrz;
  }
}

// What one target tile sums: expanded cells and directly summed leaves, in traversal order.
struct InteractionList {
  std::vector<std::int32_t> far, near;
  std::size_t nearElements = 0;
};

double distanceToBox(double cx, double cy, double cz, const Vec3& lo, const Vec3& hi) {
  const double dx = std::max({lo.x - cx, 0.0, cx - hi.x});
  const double dy = std::max({lo.y - cy, 0.0, cy - hi.y});
  const double dz = std::max({lo.z - cz, 0.0, cz - hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

void traverse(const ElementTree& tree, const Vec3& lo, const Vec3& hi, double theta,
              InteractionList& list, std::vector<std::int32_t>& stack) {
  list.far.clear();
  list.near.clear();
  list.nearElements = 0;
  const std::vector<Cell>& cells = tree.cells();
  if (cells.empty()) return;
  stack.assign(1, 0);
  while (!stack.empty()) {
    const std::int32_t index = stack.back();
    stack.pop_back();
    const Cell& c = cells[index];
    const double d = distanceToBox(c.e.cx, c.e.cy, c.e.cz, lo, hi);
    if (c.radius < theta * d) {
      list.far.push_back(index);
    } else if (c.child[0] < 0) {
      list.near.push_back(index);
      list.nearElements += c.end - c.begin;
    } else {
      // Right child pushed first so the left one is visited first: a fixed order.
      stack.push_back(c.child[1]);
      stack.push_back(c.child[0]);
    }
  }
}

// Threads only from about 1e6 element-point terms per thread (biot_savart.cpp's threshold).
constexpr double kMinTermsPerThread = 1048576.0;

}  // namespace
}  // namespace wake::detail

namespace wake {

struct SummationWorkspace::Buffers {
  detail::TreeBuffers tree;
  std::vector<std::uint32_t> order;
  std::vector<detail::InteractionList> lists;
};

SummationWorkspace::SummationWorkspace() : buffers_(std::make_unique<Buffers>()) {}
SummationWorkspace::~SummationWorkspace() = default;
SummationWorkspace::SummationWorkspace(SummationWorkspace&&) noexcept = default;
SummationWorkspace& SummationWorkspace::operator=(SummationWorkspace&&) noexcept = default;

}  // namespace wake

namespace wake::detail {

void treeSummation(std::span<const PackedSegment> elements, std::span<const Vec3> points,
                   std::span<Vec3> velocities, const TreeSummationOptions& options) {
  if (velocities.size() != points.size()) {
    throw std::invalid_argument("treeSummation: points and velocities differ in size");
  }
  if (!(options.opening_angle >= 0.0 && options.opening_angle < 1.0)) {
    throw std::invalid_argument("treeSummation: opening angle must be in [0, 1)");
  }
  if (points.size() > 0xffffffffu || elements.size() > 0xffffffffu) {
    throw std::invalid_argument("treeSummation: more than 2^32 points or elements");
  }
  if (points.empty()) return;
  if (elements.empty()) {
    std::fill(velocities.begin(), velocities.end(), Vec3{});
    return;
  }
  SummationWorkspace local;
  SummationWorkspace::Buffers& work =
      options.workspace ? options.workspace->buffers() : local.buffers();
  const ElementTree tree(elements, options.exact_segment, work.tree);
  // Targets in Morton order of their positions, so that consecutive tiles are compact.
  sortedMortonWords(points, work.tree.words, work.tree.other);
  std::vector<std::uint32_t>& order = work.order;
  order.resize(points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<std::uint32_t>(work.tree.words[i] & 0xffffffffu);
  const std::size_t n = points.size();
  const std::size_t tiles = (n + kTargetTile - 1) / kTargetTile;

  // Interaction lists first (each tile's on its own, so in parallel: a few hundred cell visits
  // per tile), so that the thread count of the sums can follow the actual work.
  std::vector<InteractionList>& lists = work.lists;
  lists.resize(tiles);  // each list is cleared by traverse(), keeping its capacity
  const int wanted = options.threads > 0 ? options.threads : omp_get_max_threads();
  const auto tile_count = static_cast<std::ptrdiff_t>(tiles);
  double terms = 0;
#pragma omp parallel num_threads(wanted) reduction(+ : terms) if (tiles >= 16)
  {
    std::vector<std::int32_t> stack;
#pragma omp for schedule(static)
    for (std::ptrdiff_t t = 0; t < tile_count; ++t) {
      const std::size_t begin = static_cast<std::size_t>(t) * kTargetTile;
      const std::size_t end = std::min(n, begin + kTargetTile);
      Vec3 lo = points[order[begin]], hi = lo;
      for (std::size_t i = begin; i < end; ++i) {
        const Vec3& p = points[order[i]];
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
      }
      InteractionList& list = lists[static_cast<std::size_t>(t)];
      traverse(tree, lo, hi, options.opening_angle, list, stack);
      terms += static_cast<double>(kTargetTile) * (static_cast<double>(list.nearElements) +
                                                   4.0 * static_cast<double>(list.far.size()));
    }
  }
  const int useful =
      static_cast<int>(std::clamp(terms / kMinTermsPerThread, 1.0, static_cast<double>(tiles)));
  const int team = std::max(1, std::min(wanted, useful));
  const std::span<const PackedSegment> sorted = tree.elements();
  const std::vector<Cell>& cells = tree.cells();

#pragma omp parallel num_threads(team)
  {
    Tile tile;
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t t = 0; t < tile_count; ++t) {
      const std::size_t begin = static_cast<std::size_t>(t) * kTargetTile;
      const std::size_t count = std::min(kTargetTile, n - begin);
      // A partial last tile is padded with its last point; the padded lanes are discarded.
      for (std::size_t i = 0; i < kTargetTile; ++i) {
        const Vec3& p = points[order[begin + std::min(i, count - 1)]];
        tile.px[i] = p.x;
        tile.py[i] = p.y;
        tile.pz[i] = p.z;
      }
      tile.clearSums();
      const InteractionList& list = lists[static_cast<std::size_t>(t)];
      for (const std::int32_t c : list.far) addMultipole(cells[c].e, tile);
      for (const std::int32_t c : list.near) {
        const std::span<const PackedSegment> leaf =
            sorted.subspan(cells[c].begin, cells[c].end - cells[c].begin);
        if (options.exact_segment) {
          addExactSegment(leaf, tile);
        } else {
          addMidpoint(leaf, tile);
        }
      }
      for (std::size_t i = 0; i < count; ++i)
        velocities[order[begin + i]] = {tile.ux[i], tile.uy[i], tile.uz[i]};
    }
  }
}

}  // namespace wake::detail
