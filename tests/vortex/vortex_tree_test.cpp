// Barnes-Hut tree summation of Eq. 10 (vortex/vortex_tree.h) against the direct sum: the order of
// the far-field expansion, the error over a wake-like scene as a function of the opening angle,
// theta = 0 reproducing the direct sum, thread independence, and the vortex blob kernel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "vortex/biot_savart.h"
#include "vortex/vortex_particle_dynamics.h"

namespace wake {
namespace {

double relativeL2(const std::vector<Vec3>& approx, const std::vector<Vec3>& exact) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    num += squaredNorm(approx[i] - exact[i]);
    den += squaredNorm(exact[i]);
  }
  return std::sqrt(num / den);
}

// 16 random nodes in a ball of radius `a` with every other segment switched off, so the cluster
// has a non-zero total strength (a closed polygon's cancels) and its far field is generic.
FilamentSet openCluster(double a, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-a / std::sqrt(3.0), a / std::sqrt(3.0));
  std::vector<Vec3> nodes(16);
  std::vector<std::uint8_t> enabled(16);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    nodes[k] = {u(rng), u(rng), u(rng)};
    enabled[k] = k % 2 == 0 ? 1 : 0;
  }
  FilamentSet set;
  set.add(nodes, 1.3, 0.02, enabled);
  return set;
}

// Directions on a sphere of radius D around the cluster.
std::vector<Vec3> sphere(double radius, std::size_t count) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < count; ++i) {
    const auto k = static_cast<double>(i);
    const double z = 1.0 - (2.0 * k + 1.0) / static_cast<double>(count), phi = 2.39996323 * k;
    const double s = std::sqrt(1.0 - z * z);
    out.push_back(radius * Vec3{s * std::cos(phi), s * std::sin(phi), z});
  }
  return out;
}

// One leaf of 8 segments expanded at distances D, 2D, 4D, 8D: the error relative to the field
// falls as (a / D)^3 (second-order expansion) for both quadratures; with the exact segment's
// own t t / 12 moment left out, or a wrong first or second moment, the order would be 2 or 1.
TEST(VortexTree, FarFieldExpansionIsThirdOrder) {
  for (const BiotSavartMethod method :
       {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    const FilamentSet set = openCluster(0.1, 7);
    std::vector<double> errors;
    for (const double d : {0.4, 0.8, 1.6, 3.2}) {
      // One target per call, so the target tile is a point and the cell is expanded for it.
      const std::vector<Vec3> points = sphere(d, 64);
      std::vector<Vec3> direct(points.size()), tree(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::span<const Vec3> x(&points[i], 1);
        inducedVelocity(set, x, std::span<Vec3>(&direct[i], 1), {method, 1, 0.0});
        inducedVelocity(set, x, std::span<Vec3>(&tree[i], 1), {method, 1, 0.95});
      }
      errors.push_back(relativeL2(tree, direct));
    }
    for (std::size_t k = 1; k < errors.size(); ++k) {
      const double order = std::log2(errors[k - 1] / errors[k]);
      EXPECT_GT(order, 2.7) << toString(method) << " doubling " << k << ": " << errors[k - 1]
                            << " -> " << errors[k];
      EXPECT_LT(order, 3.3) << toString(method) << " doubling " << k;
    }
    EXPECT_LT(errors.back(), 1e-4) << toString(method);
  }
}

// A wake-like scene: 60 random closed filaments (segments about delta long) strewn through a
// 12 x 4 x 2 m box, targets filling the same box.
struct WakeScene {
  FilamentSet filaments;
  std::vector<Vec3> points;
};

WakeScene wakeScene(std::size_t point_count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 12.0), uy(-2.0, 2.0), uz(0.0, 2.0),
      ang(0.0, 6.283);
  std::normal_distribution<double> jitter(0.0, 0.05);
  WakeScene s;
  for (int f = 0; f < 60; ++f) {
    const Vec3 c{ux(rng), uy(rng), uz(rng)};
    const double r = 0.3 + 0.5 * (f % 4), tilt = ang(rng);
    const std::size_t n = static_cast<std::size_t>(std::ceil(6.283 * r / 0.2));
    std::vector<Vec3> nodes;
    for (std::size_t k = 0; k < n; ++k) {
      const double phi = 6.283185307 * static_cast<double>(k) / static_cast<double>(n);
      nodes.push_back(c +
                      Vec3{r * std::cos(phi) * std::cos(tilt), r * std::sin(phi),
                           r * std::cos(phi) * std::sin(tilt)} +
                      Vec3{jitter(rng), jitter(rng), jitter(rng)});
    }
    s.filaments.add(nodes, (f % 3 == 0 ? -1.0 : 1.0) * (0.5 + 0.1 * f), 0.25);
  }
  for (std::size_t i = 0; i < point_count; ++i) s.points.push_back({ux(rng), uy(rng), uz(rng)});
  return s;
}

// The measured trade (README): relative L2 error against the direct sum, stated bounds with
// a margin of about 2 over what this scene gives.
TEST(VortexTree, ErrorAgainstDirectSumFallsWithOpeningAngle) {
  const WakeScene s = wakeScene(4000, 3);
  std::vector<Vec3> direct(s.points.size());
  inducedVelocity(s.filaments, s.points, direct, {BiotSavartMethod::kMidpoint, 0, 0.0});
  double previous = 1.0;
  for (const auto& [theta, bound] :
       std::vector<std::pair<double, double>>{{0.7, 2e-2}, {0.5, 5e-3}, {0.3, 1e-3}, {0.2, 3e-4}}) {
    std::vector<Vec3> tree(s.points.size());
    inducedVelocity(s.filaments, s.points, tree, {BiotSavartMethod::kMidpoint, 0, theta});
    const double error = relativeL2(tree, direct);
    RecordProperty("relative_l2_theta_" + std::to_string(theta), std::to_string(error));
    EXPECT_LT(error, bound) << "theta " << theta;
    EXPECT_LT(error, previous) << "theta " << theta;
    previous = error;
  }
}

TEST(VortexTree, ZeroOpeningAngleIsTheDirectSum) {
  const WakeScene s = wakeScene(700, 5);
  for (const BiotSavartMethod method :
       {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    std::vector<Vec3> direct(s.points.size()), tree(s.points.size());
    inducedVelocity(s.filaments, s.points, direct, {method, 1, 0.0});
    // The tree path with nothing accepted: every leaf summed directly, in another order.
    BiotSavartOptions nearly_zero{method, 1, 1e-300};
    inducedVelocity(s.filaments, s.points, tree, nearly_zero);
    EXPECT_LT(relativeL2(tree, direct), 1e-13) << toString(method);
  }
}

TEST(VortexTree, ResultDoesNotDependOnThreadCount) {
  const WakeScene s = wakeScene(3000, 11);
  std::vector<Vec3> one(s.points.size()), two(s.points.size());
  inducedVelocity(s.filaments, s.points, one, {BiotSavartMethod::kMidpoint, 1, 0.5});
  inducedVelocity(s.filaments, s.points, two, {BiotSavartMethod::kMidpoint, 2, 0.5});
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].x, two[i].x) << i;
    ASSERT_EQ(one[i].y, two[i].y) << i;
    ASSERT_EQ(one[i].z, two[i].z) << i;
  }
}

// A workspace carries only capacity: reused across calls of different sizes and kinds, it gives
// bit for bit what a fresh allocation gives.
TEST(VortexTree, ReusedWorkspaceChangesNothing) {
  const WakeScene big = wakeScene(3000, 21), small = wakeScene(500, 22);
  SummationWorkspace workspace;
  for (const WakeScene* s : {&big, &small, &big}) {
    for (const BiotSavartMethod m :
         {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
      std::vector<Vec3> fresh(s->points.size()), reused(s->points.size());
      inducedVelocity(s->filaments, s->points, fresh, {m, 1, 0.5});
      inducedVelocity(s->filaments, s->points, reused, {m, 1, 0.5, &workspace});
      for (std::size_t i = 0; i < fresh.size(); ++i) {
        ASSERT_EQ(fresh[i].x, reused[i].x) << i;
        ASSERT_EQ(fresh[i].y, reused[i].y) << i;
        ASSERT_EQ(fresh[i].z, reused[i].z) << i;
      }
    }
  }
}

TEST(VortexTree, VortexBlobsThroughTheTree) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0), w(-1.0, 1.0);
  VortexParticles vp;
  for (int p = 0; p < 2000; ++p)
    vp.add({u(rng), u(rng), 0.3 * u(rng)}, {w(rng), w(rng), w(rng)}, 0.01, 0.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 1500; ++i) points.push_back({u(rng), u(rng), u(rng)});
  std::vector<Vec3> direct(points.size()), tree(points.size());
  blobInducedVelocity(vp, points, 0.2, direct, 1);
  blobInducedVelocity(vp, points, 0.2, tree, 1, 0.5);
  EXPECT_LT(relativeL2(tree, direct), 1e-2);
  EXPECT_GT(relativeL2(tree, direct), 0.0);  // the far field was expanded, not summed directly
}

TEST(VortexTree, EdgeCasesAndBadInput) {
  const WakeScene s = wakeScene(10, 1);
  std::vector<Vec3> u(s.points.size(), Vec3{1, 1, 1});
  FilamentSet empty;
  inducedVelocity(empty, s.points, u, {BiotSavartMethod::kMidpoint, 1, 0.5});
  for (const Vec3& v : u) EXPECT_EQ(squaredNorm(v), 0.0);
  inducedVelocity(s.filaments, std::span<const Vec3>{}, std::span<Vec3>{},
                  {BiotSavartMethod::kMidpoint, 1, 0.5});
  EXPECT_THROW(inducedVelocity(s.filaments, s.points, u, {BiotSavartMethod::kMidpoint, 1, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(inducedVelocity(s.filaments, s.points, u, {BiotSavartMethod::kMidpoint, 1, -0.1}),
               std::invalid_argument);
  VortexParticles vp;
  vp.add({0, 0, 0}, {1, 0, 0}, 1.0, 0.0);
  EXPECT_THROW(blobInducedVelocity(vp, s.points, 0.1, u, 1, std::nan("")), std::invalid_argument);
  // A segment between coincident nodes contributes nothing, directly or through the tree.
  FilamentSet degenerate;
  degenerate.add(std::vector<Vec3>{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}, 1.0, 0.1);
  for (const BiotSavartMethod m : {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    inducedVelocity(degenerate, s.points, u, {m, 1, 0.0});
    for (const Vec3& v : u)
      ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  }
  // All targets at one position (a degenerate tile box) 18 m beyond the scene: the worst case.
  // Every filament is closed, so the total strength cancels and the field there is the weak
  // dipole field, while each expanded cell holds arcs whose own truncation errors do not cancel:
  // relative to that field the error is about (r_c / d)^2, not (r_c / d)^3 (measured 0.41 at
  // theta 0.5, where the root's two halves are expanded; 0.17 at 0.2; 0.032 at 0.1).
  // Inside the wake, where the near field dominates, the same settings give 0.29 % (test above).
  std::vector<Vec3> same(100, Vec3{30.0, 0.0, 0.0}), a(100), b(100);
  inducedVelocity(s.filaments, same, a, {BiotSavartMethod::kMidpoint, 1, 0.0});
  double previous = 1.0;
  for (const double theta : {0.5, 0.2, 0.1}) {
    inducedVelocity(s.filaments, same, b, {BiotSavartMethod::kMidpoint, 1, theta});
    const double error = relativeL2(b, a);
    std::printf("far target theta %.1f: relative error %.3g\n", theta, error);
    for (std::size_t i = 1; i < b.size(); ++i) ASSERT_EQ(b[i].x, b[0].x);
    EXPECT_LT(error, previous) << theta;
    EXPECT_LT(error, 0.6) << theta;
    previous = error;
  }
  EXPECT_LT(previous, 0.05);
}

}  // namespace
}  // namespace wake
