// The lattice evaluation of an induced-velocity field (synthesis/grid_interpolated_field.h) against
// direct evaluation, on the field of a ring (R = 1 m, Gamma = 1 m^2/s, delta = 0.25 m, 64
// segments) sampled at a cloud of points like the liquid around a wake: exact at lattice nodes,
// second order in the lattice spacing, and the error at the spacings a scene would use (stated,
// it is the price of the speed-up the README reports).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "synthesis/grid_interpolated_field.h"
#include "vortex/biot_savart.h"
#include "vortex/filament_set.h"

namespace wake {
namespace {

FilamentSet ring() {
  std::vector<Vec3> nodes;
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 64.0;
    nodes.push_back({std::cos(a), std::sin(a), 0.0});
  }
  FilamentSet set;
  set.add(nodes, 1.0, 0.25);
  return set;
}

InducedVelocityField direct(const FilamentSet& set) {
  return [&set](std::span<const Vec3> p, std::span<Vec3> out) { inducedVelocity(set, p, out); };
}

// Relative RMS error of `field` against direct evaluation at `points`.
double relativeRmsError(const FilamentSet& set, const InducedVelocityField& field,
                        const std::vector<Vec3>& points) {
  std::vector<Vec3> exact(points.size()), approx(points.size());
  direct(set)(points, exact);
  field(points, approx);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    num += squaredNorm(approx[i] - exact[i]);
    den += squaredNorm(exact[i]);
  }
  return std::sqrt(num / den);
}

std::vector<Vec3> cloud() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Vec3> p;
  for (int k = 0; k < 4000; ++k) p.push_back({u(rng), u(rng), 0.5 * u(rng)});
  return p;
}

TEST(GridEvaluation, ExactAtLatticeNodes) {
  const FilamentSet set = ring();
  // Points on the lattice of spacing 0.5 anchored at the points' minimum corner.
  std::vector<Vec3> points;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 3; ++k)
        points.push_back({-2.0 + 0.5 * i, -2.0 + 0.5 * j, -0.5 + 0.5 * k});
  std::vector<Vec3> exact(points.size()), approx(points.size());
  direct(set)(points, exact);
  gridInterpolated(direct(set), 0.5)(points, approx);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT(norm(approx[i] - exact[i]), 1e-12) << i;
}

TEST(GridEvaluation, SecondOrderAndStatedErrors) {
  const FilamentSet set = ring();
  const std::vector<Vec3> points = cloud();
  const double e50 = relativeRmsError(set, gridInterpolated(direct(set), 0.5), points);
  const double e25 = relativeRmsError(set, gridInterpolated(direct(set), 0.25), points);
  const double e125 = relativeRmsError(set, gridInterpolated(direct(set), 0.125), points);
  RecordProperty("rms_error_0.5", std::to_string(e50));
  RecordProperty("rms_error_0.25", std::to_string(e25));
  RecordProperty("rms_error_0.125", std::to_string(e125));
  std::printf("relative RMS error at g = 0.5 / 0.25 / 0.125 m (delta 0.25): %.4f / %.4f / %.4f\n",
              e50, e25, e125);
  // Trilinear interpolation: error ~ g^2 once g resolves delta. Measured: 0.329 / 0.111 / 0.0305
  // (ratio 3.6 from g = delta to delta / 2). g = 2 delta, the cheap setting of the README's
  // timing, costs a third of the field in RMS; g = delta a ninth.
  EXPECT_GT(e25 / e125, 3.0);
  EXPECT_LT(e125, 0.035);
  EXPECT_LT(e25, 0.12);
  EXPECT_LT(e50, 0.35);
}

TEST(GridEvaluation, RejectsBadArguments) {
  EXPECT_THROW(gridInterpolated(direct(ring()), 0.0), std::invalid_argument);
  EXPECT_THROW(gridInterpolated(InducedVelocityField{}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace wake
