// The Z-order grid search against brute force on random, clustered and out-of-box inputs, and
// its independence of the thread count.
#include "core/neighbour_search.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "core/morton.h"

namespace wake {
namespace {

std::vector<std::vector<std::uint32_t>> bruteForce(const std::vector<Vec3>& queries,
                                                   const std::vector<Vec3>& points, double r) {
  std::vector<std::vector<std::uint32_t>> out(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (std::size_t p = 0; p < points.size(); ++p)
      if (squaredNorm(points[p] - queries[q]) < r * r)
        out[q].push_back(static_cast<std::uint32_t>(p));
  return out;
}

void expectSameSets(const NeighbourLists& got,
                    const std::vector<std::vector<std::uint32_t>>& want) {
  ASSERT_EQ(got.queryCount(), want.size());
  std::size_t pairs = 0;
  for (std::size_t q = 0; q < want.size(); ++q) {
    std::vector<std::uint32_t> g(got.of(q).begin(), got.of(q).end());
    std::sort(g.begin(), g.end());
    ASSERT_EQ(g, want[q]) << "query " << q;
    pairs += g.size();
  }
  EXPECT_EQ(got.totalPairs(), pairs);
}

std::vector<Vec3> uniformPoints(std::size_t n, const Vec3& lo, const Vec3& hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> p(n);
  for (Vec3& x : p)
    for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return p;
}

TEST(MortonCode, InterleavesBits) {
  EXPECT_EQ(mortonCode(0, 0, 0), 0u);
  EXPECT_EQ(mortonCode(1, 0, 0), 1u);
  EXPECT_EQ(mortonCode(0, 1, 0), 2u);
  EXPECT_EQ(mortonCode(0, 0, 1), 4u);
  EXPECT_EQ(mortonCode(3, 0, 0), 0b1001u);
  EXPECT_EQ(mortonCode(7, 7, 7), 0b111111111u);
  EXPECT_EQ(mortonCode((1u << 21) - 1, 0, 0), 0x1249249249249249ull);
}

TEST(NeighbourSearch, MatchesBruteForceOnUniformPoints) {
  const Vec3 lo{0, 0, 0}, hi{1.0, 0.7, 0.5};
  const std::vector<Vec3> pts = uniformPoints(4000, lo, hi, 7);
  for (double r : {0.03, 0.08, 0.2}) {
    NeighbourSearch grid(lo, hi, r);
    grid.build(pts);
    NeighbourLists lists;
    grid.query(pts, lists);
    expectSameSets(lists, bruteForce(pts, pts, r));
  }
}

TEST(NeighbourSearch, MatchesBruteForceOnClusteredPointsAndDifferentQueries) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int c = 0; c < 5; ++c) {
    const Vec3 centre{0.2 + 0.15 * c, 0.5, 0.3};
    for (int k = 0; k < 600; ++k)
      pts.push_back(centre + Vec3{n01(rng), n01(rng), n01(rng)} * (0.01 + 0.02 * c));
  }
  for (int k = 0; k < 50; ++k) pts.push_back({0.5, 0.5, 0.5});  // coincident points
  const std::vector<Vec3> queries = uniformPoints(1500, {0, 0, 0}, {1, 1, 1}, 3);
  NeighbourSearch grid({0, 0, 0}, {1, 1, 1}, 0.05);
  grid.build(pts);
  NeighbourLists lists;
  grid.query(queries, lists);
  expectSameSets(lists, bruteForce(queries, pts, 0.05));
  grid.query(pts, lists);
  expectSameSets(lists, bruteForce(pts, pts, 0.05));
}

TEST(NeighbourSearch, PointsOutsideTheBoxAreStillFound) {
  const std::vector<Vec3> pts = uniformPoints(2000, {-0.3, -0.2, -0.1}, {1.3, 1.2, 1.4}, 5);
  NeighbourSearch grid({0, 0, 0}, {1, 1, 1}, 0.1);
  grid.build(pts);
  NeighbourLists lists;
  grid.query(pts, lists);
  expectSameSets(lists, bruteForce(pts, pts, 0.1));
}

// Queries in cells whose 3x3x3 block holds no point return at once (the early-out for, e.g., the
// liquid's boundary queries): sparse points, queries everywhere in and around the box, and a grid
// one cell thick on an axis.
TEST(NeighbourSearch, SparsePointsAreFoundFromEveryCell) {
  for (const Vec3 hi : {Vec3{1, 1, 1}, Vec3{1, 0.05, 1}}) {
    std::vector<Vec3> pts = uniformPoints(40, {0, 0, 0}, hi, 21);
    pts.push_back({0, 0, 0});  // in the corner cells
    pts.push_back(hi);
    const std::vector<Vec3> queries =
        uniformPoints(20000, Vec3{-0.2, -0.2, -0.2}, hi + Vec3{0.2, 0.2, 0.2}, 22);
    NeighbourSearch grid({0, 0, 0}, hi, 0.1);
    grid.build(pts);
    NeighbourLists lists;
    grid.query(queries, lists);
    const auto want = bruteForce(queries, pts, 0.1);
    expectSameSets(lists, want);
    std::size_t empty = 0;
    for (const auto& w : want) empty += w.empty() ? 1 : 0;
    // The inputs exercise both kinds: most queries have no neighbour (the early return serves
    // them when their block is empty), some have.
    EXPECT_GT(empty, queries.size() / 2);
    EXPECT_LT(empty, queries.size());
  }
}

TEST(NeighbourSearch, ZOrderIsAPermutationAndAdoptingItKeepsResults) {
  std::vector<Vec3> pts = uniformPoints(3000, {0, 0, 0}, {1, 1, 1}, 9);
  NeighbourSearch grid({0, 0, 0}, {1, 1, 1}, 0.07);
  grid.build(pts);
  std::vector<std::uint32_t> order(grid.zOrder().begin(), grid.zOrder().end());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  // Consecutive particles in Z-order are close: their mean distance is far below the mean
  // distance of consecutive particles in the random input order.
  auto meanStep = [&](const std::vector<Vec3>& p) {
    double s = 0;
    for (std::size_t k = 1; k < p.size(); ++k) s += norm(p[k] - p[k - 1]);
    return s / static_cast<double>(p.size() - 1);
  };
  std::vector<Vec3> reordered(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) reordered[k] = pts[order[k]];
  EXPECT_LT(meanStep(reordered), 0.25 * meanStep(pts));
  grid.adoptZOrder();
  NeighbourLists lists;
  grid.query(reordered, lists);
  expectSameSets(lists, bruteForce(reordered, reordered, 0.07));
}

// 1 to 4 threads (3 and 4 oversubscribe a 2-core machine, and they are what exercises lists in
// several parts).
TEST(NeighbourSearch, ResultsDoNotDependOnThreadCount) {
  const std::vector<Vec3> pts = uniformPoints(5000, {0, 0, 0}, {1, 1, 1}, 13);
  NeighbourSearch grid({0, 0, 0}, {1, 1, 1}, 0.06);
  const int saved = omp_get_max_threads();
  NeighbourLists one;
  omp_set_num_threads(1);
  grid.build(pts);
  grid.query(pts, one);
  for (int threads : {2, 3, 4}) {
    NeighbourLists many;
    omp_set_num_threads(threads);
    grid.build(pts);
    grid.query(pts, many);
    grid.query(pts, many);  // a second call reuses the kept buffers
    EXPECT_EQ(one.offsets, many.offsets) << threads << " threads";
    EXPECT_EQ(one.flattened(), many.flattened()) << threads << " threads";
  }
  omp_set_num_threads(saved);
}

// One NeighbourLists reused across calls whose thread count and query count change (more threads
// than queries leaves parts empty; fewer threads than before drops parts): every list, read
// through of() at each part's edges, equals brute force, and the kept buffers hold each pair
// once, with at most a quarter of room over the largest share each part has held (plus a 16 KB
// floor per part).
TEST(NeighbourSearch, ReusedListsFollowThreadAndQueryCounts) {
  const std::vector<Vec3> pts = uniformPoints(3000, {0, 0, 0}, {1, 1, 1}, 5);
  const std::vector<Vec3> few(pts.begin(), pts.begin() + 3);
  NeighbourSearch grid({0, 0, 0}, {1, 1, 1}, 0.08);
  grid.build(pts);
  const int saved = omp_get_max_threads();
  NeighbourLists lists;
  std::vector<std::size_t> largest;
  for (const auto& [threads, queries] : std::vector<std::pair<int, const std::vector<Vec3>*>>{
           {4, &pts}, {4, &few}, {1, &pts}, {2, &pts}, {3, &few}, {2, &few}}) {
    omp_set_num_threads(threads);
    grid.query(*queries, lists);
    SCOPED_TRACE(std::to_string(threads) + " threads, " + std::to_string(queries->size()) +
                 " queries");
    expectSameSets(lists, bruteForce(*queries, pts, 0.08));
    EXPECT_EQ(lists.parts.size(), static_cast<std::size_t>(threads));
    EXPECT_EQ(lists.flattened().size(), lists.totalPairs());
    // A part's buffer keeps the room of its largest share so far (dropped parts start anew).
    largest.resize(lists.parts.size(), 0);
    for (std::size_t p = 0; p < lists.parts.size(); ++p) {
      largest[p] = std::max(largest[p], lists.partEntries(p).size());
      EXPECT_LE(static_cast<double>(lists.parts[p].buffer.capacity()),
                1.25 * static_cast<double>(largest[p] + 400) + 4096.0)
          << "part " << p;
    }
  }
  omp_set_num_threads(saved);
}

// The order within each list, which the SPH sums add up in (so a change to the search that keeps
// it keeps every result bit for bit): the query's 3x3x3 block by cell rows in z, then y, then by
// cell along x, and within a cell by sorted slot. Checked against cells computed here from the
// positions and slots from zOrder(), for queries in sorted order, in random order and outside the
// box.
TEST(NeighbourSearch, ListsComeInRowThenCellThenSlotOrder) {
  const Vec3 lo{0, 0, 0}, hi{1.0, 0.8, 0.6};
  const double r = 0.07;
  const std::vector<Vec3> pts = uniformPoints(4000, lo, hi, 31);
  NeighbourSearch grid(lo, hi, r);
  grid.build(pts);
  const std::array<int, 3> dims = grid.cellCounts();
  std::vector<std::uint32_t> slot(pts.size());
  for (std::uint32_t k = 0; k < grid.zOrder().size(); ++k) slot[grid.zOrder()[k]] = k;
  auto cellOf = [&](const Vec3& x) {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((x[a] - lo[a]) / r)), 0, dims[a] - 1);
    return c;
  };
  std::vector<Vec3> queries(pts.begin(), pts.begin() + 800);  // random order
  std::vector<Vec3> sorted_queries;
  for (std::uint32_t k = 0; k < 800; ++k) sorted_queries.push_back(pts[grid.zOrder()[k]]);
  std::vector<Vec3> outside =
      uniformPoints(400, lo - Vec3{0.1, 0.1, 0.1}, hi + Vec3{0.1, 0.1, 0.1}, 33);
  std::size_t pairs_checked = 0;
  for (const std::vector<Vec3>* qs : {&queries, &sorted_queries, &outside}) {
    NeighbourLists lists;
    grid.query(*qs, lists);
    expectSameSets(lists, bruteForce(*qs, pts, r));
    for (std::size_t q = 0; q < qs->size(); ++q) {
      const auto list = lists.of(q);
      for (std::size_t k = 1; k < list.size(); ++k) {
        const std::array<int, 3> a = cellOf(pts[list[k - 1]]), b = cellOf(pts[list[k]]);
        const auto key_a = std::make_tuple(a[2], a[1], a[0], slot[list[k - 1]]);
        const auto key_b = std::make_tuple(b[2], b[1], b[0], slot[list[k]]);
        ASSERT_LT(key_a, key_b) << "query " << q << ", entries " << k - 1 << " and " << k;
        ++pairs_checked;
      }
    }
  }
  EXPECT_GT(pairs_checked, 10000u);
}

TEST(NeighbourSearch, RejectsBadGeometry) {
  EXPECT_THROW(NeighbourSearch({0, 0, 0}, {1, 1, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(NeighbourSearch({0, 0, 0}, {1, 0, 1}, 0.1), std::invalid_argument);
  EXPECT_THROW(NeighbourSearch({0, 0, 0}, {1000, 1000, 1000}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace wake
