// The neighbour search's inner loop (core/radius_scan.h): the vector path against the scalar one
// on lattices where many pairs sit at exactly the radius (the start lattice at h = 2 spacings has
// them at every 2nd site on an axis), both against distances in long double, and the tail handling
// for every run length and start offset. In builds without AVX-512 the vector path is the scalar
// one, so the comparisons between them are trivially equal there (the test records which paths
// it ran); the long double oracle and the run-length checks apply to both.
#include "core/radius_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace wake {
namespace {

struct Cloud {
  std::vector<double> x, y, z;
  std::vector<std::uint32_t> index;
  radius_scan::SortedPoints view() const { return {x.data(), y.data(), z.data(), index.data()}; }
  void add(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    index.push_back(static_cast<std::uint32_t>(index.size()) * 3u + 1u);  // not the slot number
  }
};

// A 9^3 lattice of spacing s shifted off the origin, so that p - q rounds differently from pair to
// pair, as in a scene.
Cloud lattice(double s, double shift) {
  Cloud c;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) c.add(shift + i * s, shift + 0.5 + j * s, shift - 0.25 + k * s);
  return c;
}

std::vector<std::uint32_t> scan(bool vector_path, const Cloud& c, std::uint32_t begin,
                                std::uint32_t end, double qx, double qy, double qz, double r2) {
  std::vector<std::uint32_t> out(end - begin + radius_scan::kSlack);
  const std::size_t n =
      vector_path
          ? radius_scan::appendWithin(c.view(), begin, end, qx, qy, qz, r2, out.data(), 0)
          : radius_scan::appendWithinScalar(c.view(), begin, end, qx, qy, qz, r2, out.data(), 0);
  out.resize(n);
  return out;
}

TEST(RadiusScan, VectorAndScalarPathsAgreeAtTheRadiusAndMatchLongDouble) {
  std::size_t borderline = 0, ambiguous = 0;
  for (double s : {0.02, 0.0123, 0.1}) {
    for (double shift : {0.0, 0.37, -1.91}) {
      const Cloud c = lattice(s, shift);
      const auto n = static_cast<std::uint32_t>(c.x.size());
      // Radii at lattice distances (1, sqrt 2, sqrt 3, 2 spacings): pairs at exactly the radius.
      for (double r : {s, std::sqrt(2.0) * s, std::sqrt(3.0) * s, 2.0 * s}) {
        const double r2 = r * r;
        for (std::uint32_t qi = 0; qi < n; qi += 37) {
          const double qx = c.x[qi], qy = c.y[qi], qz = c.z[qi];
          const std::vector<std::uint32_t> vec = scan(true, c, 0, n, qx, qy, qz, r2);
          ASSERT_EQ(vec, scan(false, c, 0, n, qx, qy, qz, r2)) << "s " << s << " r " << r;
          // Against long double, except pairs whose distance is within rounding of the radius:
          // those may go either way, but the same way in both paths (checked above).
          std::vector<std::uint32_t> want;
          for (std::uint32_t k = 0; k < n; ++k) {
            const long double dx = static_cast<long double>(c.x[k]) - qx;
            const long double dy = static_cast<long double>(c.y[k]) - qy;
            const long double dz = static_cast<long double>(c.z[k]) - qz;
            const long double d2 = dx * dx + dy * dy + dz * dz;
            const long double gap = std::fabs(d2 - static_cast<long double>(r2));
            if (gap < 1e-12L * r2) {
              ++borderline;
              const bool taken = std::find(vec.begin(), vec.end(), c.index[k]) != vec.end();
              if (taken) want.push_back(c.index[k]);
              ambiguous += taken ? 1 : 0;
            } else if (d2 < r2) {
              want.push_back(c.index[k]);
            }
          }
          ASSERT_EQ(vec, want) << "s " << s << " r " << r << " query " << qi;
        }
      }
    }
  }
  // The lattices do put pairs at the radius, and rounding takes some of them in: the agreement
  // above is tested where it matters.
  EXPECT_GT(borderline, 1000u);
  EXPECT_GT(ambiguous, 0u);
  EXPECT_LT(ambiguous, borderline);
  RecordProperty("vector_path", radius_scan::vectorised() ? "avx512" : "scalar");
}

TEST(RadiusScan, EveryRunLengthAndOffsetWritesOnlyItsSlack) {
  const Cloud c = lattice(0.05, 0.1);
  constexpr std::uint32_t kGuard = 0xDEADBEEFu;
  for (std::uint32_t begin = 0; begin < 9; ++begin) {
    for (std::uint32_t len = 0; len <= 40; ++len) {
      const std::uint32_t end = begin + len;
      // A query that takes every point of the run (r far beyond the lattice) and one that takes
      // about half of it.
      for (double r2 : {100.0, 0.05 * 0.05 * 40}) {
        std::vector<std::uint32_t> out(3 + len + radius_scan::kSlack + 4, kGuard);
        const std::size_t n = radius_scan::appendWithin(c.view(), begin, end, c.x[20], c.y[20],
                                                        c.z[20], r2, out.data(), 3);
        const std::vector<std::uint32_t> want =
            scan(false, c, begin, end, c.x[20], c.y[20], c.z[20], r2);
        ASSERT_EQ(n, 3 + want.size());
        for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(out[k], kGuard);  // before count: untouched
        for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(out[3 + k], want[k]);
        for (std::size_t k = 3 + len + radius_scan::kSlack; k < out.size(); ++k)
          EXPECT_EQ(out[k], kGuard) << "wrote past the slack, begin " << begin << " len " << len;
        if (r2 == 100.0) {
          EXPECT_EQ(want.size(), len);
        }
      }
    }
  }
}

}  // namespace
}  // namespace wake
