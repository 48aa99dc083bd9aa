#include "vortex/biot_savart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace wake {
namespace {

// Two random closed polygons with some segments switched off, and random points around them.
struct Scene {
  FilamentSet filaments;
  std::vector<Vec3> points;
};

Scene randomScene(std::size_t point_count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  for (int f = 0; f < 2; ++f) {
    std::vector<Vec3> nodes(17 + 6 * f);
    std::vector<std::uint8_t> enabled(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      nodes[k] = {u(rng), u(rng), u(rng)};
      enabled[k] = (k % 5 == 3) ? 0 : 1;
    }
    s.filaments.add(nodes, 0.7 - 1.9 * f, 0.05 + 0.1 * f, enabled);
  }
  for (std::size_t i = 0; i < point_count; ++i) s.points.push_back({u(rng), u(rng), u(rng)});
  return s;
}

// Brute-force oracle of Eq. 10 with the Rosenhead-Moore core, written directly from the formula.
Vec3 midpointOracle(const FilamentSet& set, const Vec3& x) {
  Vec3 u;
  for (const Filament& f : set.filaments()) {
    for (std::size_t k = f.first_node; k < f.first_node + f.node_count; ++k) {
      if (set.segmentEnabled()[k] == 0) continue;
      const Vec3 a = set.nodes()[k], b = set.nodes()[set.nextNode(f, k)];
      const Vec3 r = x - 0.5 * (a + b);
      const double d2 = squaredNorm(r) + f.core_radius * f.core_radius;
      u += f.circulation / (4.0 * std::numbers::pi) * cross(b - a, r) / std::pow(d2, 1.5);
    }
  }
  return u;
}

// The exact segment integral approximated by the midpoint rule on each segment cut into m parts.
Vec3 subdividedOracle(const FilamentSet& set, const Vec3& x, int m) {
  Vec3 u;
  for (const Filament& f : set.filaments()) {
    for (std::size_t k = f.first_node; k < f.first_node + f.node_count; ++k) {
      if (set.segmentEnabled()[k] == 0) continue;
      const Vec3 a = set.nodes()[k], t = set.nodes()[set.nextNode(f, k)] - a;
      for (int p = 0; p < m; ++p) {
        const Vec3 r = x - (a + ((p + 0.5) / m) * t);
        const double d2 = squaredNorm(r) + f.core_radius * f.core_radius;
        u += f.circulation / (4.0 * std::numbers::pi) * cross(t / m, r) / std::pow(d2, 1.5);
      }
    }
  }
  return u;
}

// Sizes around the internal tile of 128 points exercise the padded last tile.
TEST(BiotSavart, MidpointMatchesBruteForceOracle) {
  for (std::size_t n : {1u, 127u, 128u, 129u, 300u}) {
    const Scene s = randomScene(n, 7);
    std::vector<Vec3> u(n);
    inducedVelocity(s.filaments, s.points, u, {BiotSavartMethod::kMidpoint, 2});
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 expected = midpointOracle(s.filaments, s.points[i]);
      EXPECT_LE(norm(u[i] - expected), 1e-12 * (1.0 + norm(expected))) << "n = " << n;
    }
  }
}

// The subdivided midpoint rule errs by O(m^-2); Richardson extrapolation from m = 1000 and 2000
// leaves O(m^-4), about 1e-12 here, so 1e-9 (velocities are of order 1 m/s) is a tight check.
TEST(BiotSavart, ExactSegmentMatchesFinelySubdividedMidpointRule) {
  const Scene s = randomScene(50, 11);
  std::vector<Vec3> u(s.points.size());
  inducedVelocity(s.filaments, s.points, u, {BiotSavartMethod::kExactSegment, 1});
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Vec3 coarse = subdividedOracle(s.filaments, s.points[i], 1000);
    const Vec3 fine = subdividedOracle(s.filaments, s.points[i], 2000);
    const Vec3 expected = (4.0 * fine - coarse) / 3.0;
    EXPECT_LE(norm(u[i] - expected), 1e-9) << "point " << i << ", |u| = " << norm(expected);
  }
}

// For one infinite-like straight segment, the exact formula gives the regularised line vortex
// Gamma d / (2 pi (d^2 + delta^2)) at distance d from its middle (segment length 2e4 d).
TEST(BiotSavart, LongStraightSegmentGivesRegularisedLineVortex) {
  FilamentSet set;
  const std::vector<Vec3> line = {{0, 0, -1e4}, {0, 0, 1e4}};
  set.add(line, 3.0, 0.5, std::vector<std::uint8_t>{1, 0});
  const std::vector<Vec3> points = {{1, 0, 0}, {0, 0.25, 0}};
  std::vector<Vec3> u(2);
  inducedVelocity(set, points, u, {BiotSavartMethod::kExactSegment, 1});
  for (std::size_t i = 0; i < 2; ++i) {
    const double d = norm(points[i]);
    const double expected = 3.0 * d / (2.0 * std::numbers::pi * (d * d + 0.25));
    const Vec3 direction = cross(Vec3{0, 0, 1}, points[i]) / d;
    EXPECT_NEAR(dot(u[i], direction), expected, 1e-8 * expected);
    EXPECT_NEAR(norm(u[i] - dot(u[i], direction) * direction), 0.0, 1e-12);
  }
}

TEST(BiotSavart, DisabledSegmentsContributeNothing) {
  for (BiotSavartMethod method : {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    const std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<Vec3> points = {{0.3, 0.4, 0.2}, {2, -1, 0.5}};
    FilamentSet all, one_off, only_that, none;
    all.add(nodes, 1.3, 0.1);
    one_off.add(nodes, 1.3, 0.1, std::vector<std::uint8_t>{1, 1, 0, 1});
    only_that.add(nodes, 1.3, 0.1, std::vector<std::uint8_t>{0, 0, 1, 0});
    none.add(nodes, 1.3, 0.1, std::vector<std::uint8_t>{0, 0, 0, 0});
    std::vector<Vec3> u_all(2), u_off(2), u_that(2), u_none(2);
    inducedVelocity(all, points, u_all, {method, 1});
    inducedVelocity(one_off, points, u_off, {method, 1});
    inducedVelocity(only_that, points, u_that, {method, 1});
    inducedVelocity(none, points, u_none, {method, 1});
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LE(norm(u_off[i] + u_that[i] - u_all[i]), 1e-14);
      EXPECT_EQ(u_none[i], (Vec3{0, 0, 0}));
    }
  }
}

// 70000 points x 33 enabled segments = 2.3e6 pairs, enough for the second thread to be used.
TEST(BiotSavart, ResultDoesNotDependOnThreadCount) {
  const Scene s = randomScene(70000, 3);
  for (BiotSavartMethod method : {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    std::vector<Vec3> one(s.points.size()), two(s.points.size());
    inducedVelocity(s.filaments, s.points, one, {method, 1});
    inducedVelocity(s.filaments, s.points, two, {method, 2});
    for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]);
  }
}

TEST(BiotSavart, HandlesEmptyInputsAndRejectsMismatchedSizes) {
  FilamentSet empty;
  std::vector<Vec3> points = {{1, 2, 3}};
  std::vector<Vec3> u = {{9, 9, 9}};
  inducedVelocity(empty, points, u);
  EXPECT_EQ(u[0], (Vec3{0, 0, 0}));
  inducedVelocity(empty, std::span<const Vec3>{}, std::span<Vec3>{});
  std::vector<Vec3> wrong(2);
  EXPECT_THROW(inducedVelocity(empty, points, wrong), std::invalid_argument);
}

TEST(BiotSavart, MethodNamesRoundTrip) {
  for (BiotSavartMethod m : {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    EXPECT_EQ(biotSavartMethodFromString(toString(m)), m);
  }
  EXPECT_THROW(biotSavartMethodFromString("tree"), std::invalid_argument);
}

}  // namespace
}  // namespace wake
