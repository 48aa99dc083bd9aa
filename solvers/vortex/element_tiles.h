// The inner loops shared by the direct and the tree summation of regularised vortex elements
// (biot_savart.cpp, vortex_tree.cpp, vortex_particle_dynamics.cpp). Internal to wake_vortex.
//
// Points are processed in tiles copied to structure-of-arrays form; the loop over a tile's points
// is innermost, so each element's constants are broadcast once and the point loop vectorises.
// A tile's coordinates and sums (6 x N doubles) stay in L1 while the elements stream past.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

namespace wake::detail {

// One regularised vortex element, packed so the inner loops read no bookkeeping (64 bytes).
//  - a filament segment p_j -> p_j+1 under the midpoint rule (Eq. 10): anchor = midpoint tau_j,
//    t = p_j+1 - p_j (m), coef = Gamma / (4 pi) (m^2/s);
//  - the same segment integrated exactly: anchor = p_j, same t and coef;
//  - a vortex blob (vortex particle method): anchor = x_p, t = V_p omega_p / (4 pi) (m^4/s),
//    coef = 1, which is the midpoint form with the strength folded into t.
// In every case the element's vector strength is alpha = coef t and its far field is
// alpha x r / |r|^3.
struct PackedSegment {
  double ax, ay, az;  // anchor, m
  double tx, ty, tz;  // t
  double coef;        // multiplies t
  double delta2;      // core radius squared, m^2
};

template <std::size_t N>
struct PointTile {
  static constexpr std::size_t kSize = N;
  alignas(64) std::array<double, N> px, py, pz, ux, uy, uz;

  void clearSums() {
    ux.fill(0.0);
    uy.fill(0.0);
    uz.fill(0.0);
  }
};

// Adds the Rosenhead-Moore midpoint term coef t x r / (|r|^2 + delta^2)^(3/2), r = x - anchor, of
// every element to every lane, in element order.
template <std::size_t N>
void addMidpoint(std::span<const PackedSegment> segments, PointTile<N>& tile) {
  for (const PackedSegment& s : segments) {
    const double ax = s.ax, ay = s.ay, az = s.az, tx = s.tx, ty = s.ty, tz = s.tz;
    const double coef = s.coef, delta2 = s.delta2;
#pragma omp simd
    for (std::size_t i = 0; i < N; ++i) {
      const double rx = tile.px[i] - ax, ry = tile.py[i] - ay, rz = tile.pz[i] - az;
      const double d2 = rx * rx + ry * ry + rz * rz + delta2;
      const double w = coef / (d2 * std::sqrt(d2));
      tile.ux[i] += w * (ty * rz - tz * ry);
      tile.uy[i] += w * (tz * rx - tx * rz);
      tile.uz[i] += w * (tx * ry - ty * rx);
    }
  }
}

// Adds the closed-form integral of the Rosenhead-Moore kernel along the straight segment
// anchor -> anchor + t: c / (|c|^2 + delta^2 |t|^2) (r1.t / d1 - r2.t / d2), c = t x r1,
// d_k = sqrt(|r_k|^2 + delta^2).
template <std::size_t N>
void addExactSegment(std::span<const PackedSegment> segments, PointTile<N>& tile) {
  for (const PackedSegment& s : segments) {
    const double ax = s.ax, ay = s.ay, az = s.az, tx = s.tx, ty = s.ty, tz = s.tz;
    const double coef = s.coef, delta2 = s.delta2;
    const double core2 = delta2 * (tx * tx + ty * ty + tz * tz);
#pragma omp simd
    for (std::size_t i = 0; i < N; ++i) {
      const double rx = tile.px[i] - ax, ry = tile.py[i] - ay, rz = tile.pz[i] - az;
      // r2 is formed explicitly, not as |r1|^2 - 2 r1.t + |t|^2, which cancels near p + t.
      const double sx = rx - tx, sy = ry - ty, sz = rz - tz;
      const double cx = ty * rz - tz * ry, cy = tz * rx - tx * rz, cz = tx * ry - ty * rx;
      const double d1 = std::sqrt(rx * rx + ry * ry + rz * rz + delta2);
      const double d2 = std::sqrt(sx * sx + sy * sy + sz * sz + delta2);
      const double r1t = rx * tx + ry * ty + rz * tz, r2t = sx * tx + sy * ty + sz * tz;
      const double cc = cx * cx + cy * cy + cz * cz + core2;
      const double w = coef * (r1t * d2 - r2t * d1) / (cc * d1 * d2);
      tile.ux[i] += w * cx;
      tile.uy[i] += w * cy;
      tile.uz[i] += w * cz;
    }
  }
}

}  // namespace wake::detail
