// Ordering a section's vertices into a closed polygon
// (docs/method.md#filament-sampling-fig-3-eq-5): angle sort around the centroid works for
// star-shaped sections only; nearest-neighbour chaining works for any section, and between
// disconnected pieces it jumps farther than Ld, so Eq. 5 switches the jumps off. All point sets lie
// in the plane x = 0.3 (e = +x) and are spaced <= 0.1 m along their curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "synthesis/filament_sampling.h"
#include "vortex/filament_set.h"

namespace wake {
namespace {

constexpr double kPlaneX = 0.3;
const Vec3 kNormal{1.0, 0.0, 0.0};

Vec3 inPlane(double y, double z) {
  return {kPlaneX, y, z};
}

Vec3 polar(double r, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return inPlane(r * std::cos(a), r * std::sin(a));
}

// A C-shaped band (not star-shaped around its centroid), as one closed loop in loop order:
// outer arc r = 1 from 40 to 320 degrees (49 steps of 0.0997 m), radial end at 320 degrees
// (0.9, 0.8, 0.7), inner arc r = 0.6 back to 40 degrees (30 steps of 0.0977 m), radial end at
// 40 degrees. The band is 0.4 m wide, four times the spacing.
std::vector<Vec3> cShape() {
  std::vector<Vec3> p;
  for (int k = 0; k <= 49; ++k) p.push_back(polar(1.0, 40.0 + 280.0 * k / 49.0));
  for (const double r : {0.9, 0.8, 0.7}) p.push_back(polar(r, 320.0));
  for (int k = 0; k <= 30; ++k) p.push_back(polar(0.6, 320.0 - 280.0 * k / 30.0));
  for (const double r : {0.7, 0.8, 0.9}) p.push_back(polar(r, 40.0));
  return p;
}

// Proper 2D crossing of segments ab and cd in the (y, z) plane.
bool segmentsCross(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto orient = [](const Vec3& p, const Vec3& q, const Vec3& r) {
    return (q.y - p.y) * (r.z - p.z) - (q.z - p.z) * (r.y - p.y);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0.0 && o3 * o4 < 0.0;
}

std::vector<Vec3> apply(const std::vector<Vec3>& points, const std::vector<std::size_t>& order) {
  std::vector<Vec3> out;
  for (const std::size_t k : order) out.push_back(points[k]);
  return out;
}

// Number of crossing pairs of non-adjacent segments of the closed polygon.
int selfCrossings(const std::vector<Vec3>& poly) {
  const std::size_t n = poly.size();
  int crossings = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // they share node 0
      crossings += segmentsCross(poly[i], poly[i + 1], poly[j], poly[(j + 1) % n]) ? 1 : 0;
    }
  return crossings;
}

double maxSegment(const std::vector<Vec3>& poly) {
  double longest = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    longest = std::max(longest, norm(poly[(k + 1) % poly.size()] - poly[k]));
  return longest;
}

int longSegments(const std::vector<Vec3>& poly, double longer_than) {
  int count = 0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    count += norm(poly[(k + 1) % poly.size()] - poly[k]) > longer_than ? 1 : 0;
  return count;
}

bool isPermutation(std::vector<std::size_t> order, std::size_t n) {
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> identity(n);
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  return order == identity;
}

std::vector<Vec3> shuffled(std::vector<Vec3> points, unsigned seed) {
  std::mt19937 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

// Chaining oracle: every step goes to the nearest point not yet visited (brute force).
void expectNearestNeighbourSteps(const std::vector<Vec3>& points,
                                 const std::vector<std::size_t>& order) {
  std::vector<std::uint8_t> used(points.size(), 0);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    used[order[k]] = 1;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < points.size(); ++j)
      if (!used[j]) nearest = std::min(nearest, norm(points[j] - points[order[k]]));
    EXPECT_EQ(norm(points[order[k + 1]] - points[order[k]]), nearest) << "step " << k;
  }
}

TEST(PolygonOrdering, AngleSortRecoversAStarShapedRing) {
  std::vector<Vec3> ring;
  for (int k = 0; k < 40; ++k) ring.push_back(polar(0.6, 9.0 * k));
  const std::vector<Vec3> points = shuffled(ring, 7);
  const auto order = orderPolygon(points, kNormal, WakeParameters::Ordering::kAngle, 0);
  ASSERT_TRUE(isPermutation(order, points.size()));
  const std::vector<Vec3> poly = apply(points, order);
  const double step = 2.0 * 0.6 * std::sin(4.5 * std::numbers::pi / 180.0);  // 0.0942 m
  EXPECT_NEAR(maxSegment(poly), step, 1e-12);
  EXPECT_EQ(selfCrossings(poly), 0);
}

TEST(PolygonOrdering, ChainFollowsANonStarShapedSectionWhereAngleSortFails) {
  const std::vector<Vec3> points = shuffled(cShape(), 11);
  ASSERT_EQ(points.size(), 87u);
  const std::size_t start = 5;

  const auto chain = orderPolygon(points, kNormal, WakeParameters::Ordering::kChain, start);
  ASSERT_TRUE(isPermutation(chain, points.size()));
  // The chain restarts after its first pass's longest jump, so it need not begin at `start`.
  expectNearestNeighbourSteps(points, chain);
  const std::vector<Vec3> chained = apply(points, chain);
  EXPECT_LE(maxSegment(chained), 0.1 + 1e-12);  // neighbours only, the closing segment too
  EXPECT_EQ(selfCrossings(chained), 0);

  // The angle sort interleaves the two arcs (same angles around the centroid): it zigzags
  // across the 0.4 m band. (An angle-sorted polygon is star-shaped about its centre, so it never
  // crosses itself; it fails by jumping.)
  const auto angle = orderPolygon(points, kNormal, WakeParameters::Ordering::kAngle, start);
  ASSERT_TRUE(isPermutation(angle, points.size()));
  const std::vector<Vec3> sorted = apply(points, angle);
  EXPECT_GT(maxSegment(sorted), 0.3);
  EXPECT_GE(longSegments(sorted, 0.25), 20);
  EXPECT_EQ(longSegments(chained, 0.25), 0);
  // With Ld = 1.5 spacings Eq. 5 keeps every segment of the chain and drops the zigzags.
  FilamentSet chain_set, angle_set;
  chain_set.addGatedByLength(chained, 1.0, 0.05, 0.15);
  angle_set.addGatedByLength(sorted, 1.0, 0.05, 0.15);
  EXPECT_EQ(chain_set.enabledSegmentCount(), points.size());
  EXPECT_LT(angle_set.enabledSegmentCount(), points.size() - 2);
}

TEST(PolygonOrdering, ChainJumpsBetweenDisconnectedLoopsAreSwitchedOff) {
  // Two rings of radius 0.3 m, 19 points each (0.099 m apart), centres 2 m apart.
  std::vector<Vec3> points;
  for (const double cy : {-1.0, 1.0})
    for (int k = 0; k < 19; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 19.0;
      points.push_back(inPlane(cy + 0.3 * std::cos(a), 0.3 * std::sin(a)));
    }
  const std::vector<Vec3> mixed = shuffled(points, 3);
  const std::size_t start = 0;
  const auto order = orderPolygon(mixed, kNormal, WakeParameters::Ordering::kChain, start);
  ASSERT_TRUE(isPermutation(order, mixed.size()));
  expectNearestNeighbourSteps(mixed, order);
  const std::vector<Vec3> poly = apply(mixed, order);
  // One loop fully, then the other: the sides of y change exactly twice around the polygon.
  int switches = 0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    switches += (poly[k].y < 0.0) != (poly[(k + 1) % poly.size()].y < 0.0) ? 1 : 0;
  EXPECT_EQ(switches, 2);

  constexpr double kLd = 0.6;
  FilamentSet set;
  set.addGatedByLength(poly, 1.0, 0.05, kLd);
  EXPECT_EQ(set.enabledSegmentCount(), poly.size() - 2);
  const auto enabled = set.segmentEnabled();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec3& a = poly[k];
    const Vec3& b = poly[(k + 1) % poly.size()];
    const bool jump = (a.y < 0.0) != (b.y < 0.0);
    EXPECT_EQ(enabled[k], jump ? 0 : 1) << "segment " << k;
    if (jump)
      EXPECT_GT(norm(b - a), 1.4 - 1e-12);  // at least the 2 m gap minus both radii
    else
      EXPECT_LT(norm(b - a), 0.1);
  }
}

TEST(PolygonOrdering, OrientReversesOnlyAgainstTheDirection) {
  std::vector<Vec3> square = {inPlane(0, 0), inPlane(1, 0), inPlane(1, 1), inPlane(0, 1)};
  const std::vector<Vec3> original = square;
  // Tangent at node 1: node 2 - node 0 = (0, 1, 1).
  EXPECT_FALSE(orientPolygon(square, 1, {0.0, 0.0, 1.0}));
  EXPECT_EQ(square, original);
  EXPECT_TRUE(orientPolygon(square, 1, {0.0, 0.0, -1.0}));
  EXPECT_EQ(square, std::vector<Vec3>(original.rbegin(), original.rend()));
  EXPECT_EQ(nearestNode(original, inPlane(0.9, 0.8)), 2u);
}

}  // namespace
}  // namespace wake
