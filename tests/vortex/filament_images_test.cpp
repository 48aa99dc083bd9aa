// Mirror images in the floor and the free surface (vortex/filament_images.h), against two
// oracles: the straight line the images of a vertical line add up to, and the boundary condition
// itself (no velocity through either plane) for a tilted, bent line.
#include "vortex/filament_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vortex/biot_savart.h"

namespace wake {
namespace {

constexpr double kFloor = 0.2, kLid = 1.2;  // m: a liquid 1 m deep
constexpr double kDepth = kLid - kFloor;

// An open line (its closing segment off) through `nodes`, Gamma = 0.8 m^2/s, delta = 0.05 m.
FilamentSet openLine(const std::vector<Vec3>& nodes) {
  FilamentSet set;
  std::vector<std::uint8_t> enabled(nodes.size(), 1);
  enabled.back() = 0;
  set.add(nodes, 0.8, 0.05, enabled);
  return set;
}

std::vector<Vec3> verticalNodes(double z0, double z1, int segments) {
  std::vector<Vec3> nodes;
  for (int k = 0; k <= segments; ++k) nodes.push_back({0.3, -0.1, z0 + (z1 - z0) * k / segments});
  return nodes;
}

TEST(FilamentImages, FiveCopiesWithTheFlagsCarriedOver) {
  const FilamentSet line = openLine(verticalNodes(kFloor, kLid, 4));
  FilamentSet imaged;
  addMirrorImages(line, kFloor, imaged);
  ASSERT_EQ(imaged.filamentCount(), 5u);
  EXPECT_EQ(imaged.nodeCount(), 25u);
  // Each copy keeps one segment off: the one joining its two ends.
  EXPECT_EQ(imaged.enabledSegmentCount(), 20u);
  for (const Filament& f : imaged.filaments()) {
    EXPECT_EQ(f.circulation, 0.8);
    EXPECT_EQ(f.core_radius, 0.05);
    const Vec3 a = imaged.nodes()[f.first_node];
    const Vec3 b = imaged.nodes()[f.first_node + f.node_count - 1];
    EXPECT_NEAR(std::abs(b.z - a.z), kDepth, 1e-12);
    EXPECT_EQ(imaged.segmentEnabled()[f.first_node + f.node_count - 1], 0);
  }
}

// A vertical line from the floor to the lid and its images are the straight line from
// floor - 2 H to lid + 2 H, run the same way: the velocity agrees with that line's to round-off.
TEST(FilamentImages, VerticalLineContinuesStraightThroughBothPlanes) {
  const FilamentSet line = openLine(verticalNodes(kFloor, kLid, 4));
  FilamentSet imaged;
  addMirrorImages(line, kFloor, imaged);
  const FilamentSet straight = openLine(verticalNodes(kFloor - 2 * kDepth, kLid + 2 * kDepth, 20));
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i)
    points.push_back({0.3 + 0.6 * std::cos(0.7 * i), -0.1 + 0.5 * std::sin(1.3 * i),
                      kFloor + kDepth * (i % 9) / 8.0});
  std::vector<Vec3> u(points.size()), v(points.size());
  const BiotSavartOptions exact{BiotSavartMethod::kExactSegment};
  inducedVelocity(imaged, points, u, exact);
  inducedVelocity(straight, points, v, exact);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(u[i].x, v[i].x, 1e-12 + 1e-9 * norm(v[i]));
    EXPECT_NEAR(u[i].y, v[i].y, 1e-12 + 1e-9 * norm(v[i]));
    EXPECT_NEAR(u[i].z, v[i].z, 1e-12 + 1e-9 * norm(v[i]));
  }
}

// A line leaning 30 degrees and bent, from the floor to the lid: without images its velocity
// crosses both planes (0.12-0.14 m/s against 0.66-0.70 m/s along them, measured); with them,
// what is left through each plane is the missing third reflection's (measured 0.0024-0.0025
// m/s, 0.4 % of the velocity along the plane; bound 1 %).
TEST(FilamentImages, TiltedLineInducesNoFlowThroughFloorOrSurface) {
  std::vector<Vec3> nodes;
  for (int k = 0; k <= 10; ++k) {
    const double s = k / 10.0;
    nodes.push_back({0.3 + 0.58 * kDepth * s, -0.1 + 0.2 * s * s, kFloor + kDepth * s});
  }
  const FilamentSet line = openLine(nodes);
  FilamentSet imaged;
  addMirrorImages(line, kFloor, imaged);
  for (const double plane : {kFloor, kLid}) {
    std::vector<Vec3> points;
    for (int i = 0; i < 64; ++i) {
      const double a = 0.098 * i, r = 0.3 + 0.4 * (i % 4);
      const Vec3 foot = plane == kFloor ? nodes.front() : nodes.back();
      points.push_back({foot.x + r * std::cos(a), foot.y + r * std::sin(a), plane});
    }
    std::vector<Vec3> bare(points.size()), with(points.size());
    const BiotSavartOptions exact{BiotSavartMethod::kExactSegment};
    inducedVelocity(line, points, bare, exact);
    inducedVelocity(imaged, points, with, exact);
    double bare_normal = 0, with_normal = 0, along = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      bare_normal = std::max(bare_normal, std::abs(bare[i].z));
      with_normal = std::max(with_normal, std::abs(with[i].z));
      along = std::max(along, std::hypot(with[i].x, with[i].y));
    }
    std::printf("plane z = %.1f: max |u_z| %.3e without images, %.3e with; max |u_h| %.3e\n", plane,
                bare_normal, with_normal, along);
    EXPECT_GT(bare_normal, 0.1 * along);
    EXPECT_LT(with_normal, 0.01 * along);
    EXPECT_LT(with_normal, 0.05 * bare_normal);
  }
}

}  // namespace
}  // namespace wake
