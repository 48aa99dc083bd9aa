#include "synthesis/grid_interpolated_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace wake {

InducedVelocityField gridInterpolated(InducedVelocityField exact, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("gridInterpolated: spacing must be > 0");
  if (!exact) throw std::invalid_argument("gridInterpolated: no field to interpolate");
  return [exact = std::move(exact), spacing](std::span<const Vec3> points, std::span<Vec3> out) {
    if (points.empty()) return;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (const Vec3& p : points)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    std::array<std::size_t, 3> n{};
    for (int a = 0; a < 3; ++a)
      n[a] = static_cast<std::size_t>(std::floor((hi[a] - lo[a]) / spacing)) + 2;
    std::vector<Vec3> nodes;
    nodes.reserve(n[0] * n[1] * n[2]);
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t j = 0; j < n[1]; ++j)
        for (std::size_t i = 0; i < n[0]; ++i)
          nodes.push_back(
              lo + Vec3{static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)} *
                       spacing);
    std::vector<Vec3> values(nodes.size());
    exact(nodes, values);
    auto at = [&](std::size_t i, std::size_t j, std::size_t k) {
      return values[(k * n[1] + j) * n[0] + i];
    };
    const auto m = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(static) if (m > 8192)
    for (std::ptrdiff_t q = 0; q < m; ++q) {
      std::array<std::size_t, 3> c{};
      std::array<double, 3> t{};
      for (int a = 0; a < 3; ++a) {
        const double u = (points[q][a] - lo[a]) / spacing;
        c[a] = std::min(static_cast<std::size_t>(u), n[a] - 2);
        t[a] = u - static_cast<double>(c[a]);
      }
      Vec3 v{};
      for (int dk = 0; dk < 2; ++dk)
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const double w =
                (di ? t[0] : 1.0 - t[0]) * (dj ? t[1] : 1.0 - t[1]) * (dk ? t[2] : 1.0 - t[2]);
            v += at(c[0] + di, c[1] + dj, c[2] + dk) * w;
          }
      out[q] = v;
    }
  };
}

}  // namespace wake
