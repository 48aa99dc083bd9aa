#include "vortex/biot_savart.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace wake {
namespace {

// Points are processed in tiles copied to structure-of-arrays form; the loop over a tile's points
// is innermost, so each segment's constants are broadcast once and the point loop vectorises.
// A tile's coordinates and sums (6 x 128 doubles) stay in L1 while all segments stream past.
constexpr std::size_t kTile = 128;

// One enabled segment, packed so the inner loops read no filament bookkeeping (64 bytes).
struct PackedSegment {
  double ax, ay, az;  // midpoint tau_j (kMidpoint) or start node p_j (kExactSegment), m
  double tx, ty, tz;  // t_j = p_j+1 - p_j, m
  double coef;        // Gamma / (4 pi), m^2/s
  double delta2;      // delta^2, m^2
};

struct Tile {
  alignas(64) std::array<double, kTile> px, py, pz, ux, uy, uz;
};

std::vector<PackedSegment> packSegments(const FilamentSet& set, BiotSavartMethod method) {
  std::vector<PackedSegment> out;
  out.reserve(set.enabledSegmentCount());
  const auto nodes = set.nodes();
  const auto enabled = set.segmentEnabled();
  for (const Filament& f : set.filaments()) {
    const double coef = f.circulation / (4.0 * std::numbers::pi);
    const double delta2 = f.core_radius * f.core_radius;
    for (std::size_t k = f.first_node; k < f.first_node + f.node_count; ++k) {
      if (enabled[k] == 0) continue;  // sign(p_j, p_j+1) = 0, Eq. 5
      const Vec3& a = nodes[k];
      const Vec3 t = nodes[set.nextNode(f, k)] - a;
      const Vec3 anchor = method == BiotSavartMethod::kMidpoint ? a + 0.5 * t : a;
      out.push_back({anchor.x, anchor.y, anchor.z, t.x, t.y, t.z, coef, delta2});
    }
  }
  return out;
}

// Eq. 10 with the Rosenhead-Moore core: t x r / (|r|^2 + delta^2)^(3/2), r = x - tau.
void midpointTile(std::span<const PackedSegment> segments, Tile& tile) {
  for (const PackedSegment& s : segments) {
    const double ax = s.ax, ay = s.ay, az = s.az, tx = s.tx, ty = s.ty, tz = s.tz;
    const double coef = s.coef, delta2 = s.delta2;
#pragma omp simd
    for (std::size_t i = 0; i < kTile; ++i) {
      const double rx = tile.px[i] - ax, ry = tile.py[i] - ay, rz = tile.pz[i] - az;
      const double d2 = rx * rx + ry * ry + rz * rz + delta2;
      const double w = coef / (d2 * std::sqrt(d2));
      tile.ux[i] += w * (ty * rz - tz * ry);
      tile.uy[i] += w * (tz * rx - tx * rz);
      tile.uz[i] += w * (tx * ry - ty * rx);
    }
  }
}

// Closed-form integral of the Rosenhead-Moore kernel along the straight segment p -> p + t:
// c / (|c|^2 + delta^2 |t|^2) (r1.t / d1 - r2.t / d2), c = t x r1, d_k = sqrt(|r_k|^2 + delta^2).
void exactSegmentTile(std::span<const PackedSegment> segments, Tile& tile) {
  for (const PackedSegment& s : segments) {
    const double ax = s.ax, ay = s.ay, az = s.az, tx = s.tx, ty = s.ty, tz = s.tz;
    const double coef = s.coef, delta2 = s.delta2;
    const double core2 = delta2 * (tx * tx + ty * ty + tz * tz);
#pragma omp simd
    for (std::size_t i = 0; i < kTile; ++i) {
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

// A thread gets at least kMinPairsPerThread interactions (about 1 ms): below that, waking and
// joining threads, or waiting for one the OS has descheduled on a busy machine, costs more than
// it saves (a ring of 512 nodes has only 2.6e5 pairs per evaluation).
constexpr std::size_t kMinPairsPerThread = std::size_t{1} << 20;

int threadsFor(std::size_t pairs, std::size_t tiles, int requested) {
  const std::size_t wanted = requested > 0 ? static_cast<std::size_t>(requested)
                                           : static_cast<std::size_t>(omp_get_max_threads());
  const std::size_t useful = std::max<std::size_t>(1, std::min(tiles, pairs / kMinPairsPerThread));
  return static_cast<int>(std::min(wanted, useful));
}

void evaluateTile(std::span<const PackedSegment> segments, BiotSavartMethod method, Tile& tile) {
  tile.ux.fill(0.0);
  tile.uy.fill(0.0);
  tile.uz.fill(0.0);
  if (method == BiotSavartMethod::kMidpoint) {
    midpointTile(segments, tile);
  } else {
    exactSegmentTile(segments, tile);
  }
}

}  // namespace

BiotSavartMethod biotSavartMethodFromString(std::string_view name) {
  if (name == "midpoint") return BiotSavartMethod::kMidpoint;
  if (name == "exact_segment") return BiotSavartMethod::kExactSegment;
  throw std::invalid_argument("unknown Biot-Savart method '" + std::string(name) +
                              "' (expected midpoint or exact_segment)");
}

std::string_view toString(BiotSavartMethod method) {
  return method == BiotSavartMethod::kMidpoint ? "midpoint" : "exact_segment";
}

void inducedVelocity(const FilamentSet& filaments, std::span<const Vec3> points,
                     std::span<Vec3> velocities, const BiotSavartOptions& options) {
  if (velocities.size() != points.size()) {
    throw std::invalid_argument("inducedVelocity: points and velocities differ in size");
  }
  const std::vector<PackedSegment> segments = packSegments(filaments, options.method);
  const std::size_t n = points.size();
  const std::size_t tiles = (n + kTile - 1) / kTile;
  const auto tile_count = static_cast<std::ptrdiff_t>(tiles);
  const int threads = threadsFor(n * segments.size(), tiles, options.threads);

#pragma omp parallel num_threads(threads)
  {
    Tile tile;
#pragma omp for schedule(static)
    for (std::ptrdiff_t t = 0; t < tile_count; ++t) {
      const std::size_t begin = static_cast<std::size_t>(t) * kTile;
      const std::size_t count = std::min(kTile, n - begin);
      // A partial last tile is padded with its last point so the inner loops keep a fixed trip
      // count; the padded lanes' results are discarded.
      for (std::size_t i = 0; i < kTile; ++i) {
        const Vec3& p = points[begin + std::min(i, count - 1)];
        tile.px[i] = p.x;
        tile.py[i] = p.y;
        tile.pz[i] = p.z;
      }
      evaluateTile(segments, options.method, tile);
      for (std::size_t i = 0; i < count; ++i) {
        velocities[begin + i] = {tile.ux[i], tile.uy[i], tile.uz[i]};
      }
    }
  }
}

}  // namespace wake
