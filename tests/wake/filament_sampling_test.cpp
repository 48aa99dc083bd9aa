// Filament sampling (paper Fig. 3, Eq. 5; docs/method.md#filament-sampling-fig-3-eq-5) on a
// half-submerged vertical cylinder built by hand: radius R = 0.5 m, height H = 2 m standing on
// z = 0, boundary particles in rings of 32 every 0.1 m up the side plus a 0.1 m lattice on both
// caps; liquid on a 0.1 m lattice around it up to z = 0.95 m (depth about H / 2), all moving at
// v0 = (1, 0, 0) m/s. The section through the side point s at (0, R, 0.5) (plane alpha: x = 0,
// d0 = 0.05 m) is a rectangle; below beta it is a U: both sides up to z = 0.9 and the bottom cap's
// line. Its one segment across the top (length 2R = 1 m > Ld = 0.6 m) must be the only one
// switched off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/simulation_state.h"
#include "synthesis/filament_emission.h"
#include "synthesis/filament_sampling.h"
#include "synthesis/wake_state.h"
#include "vortex/separation_detection.h"

namespace wake {
namespace {

constexpr double kRadius = 0.5, kHeight = 2.0, kSpacing = 0.1, kH = 0.2;
constexpr int kRingCount = 32;  // particles per ring; ring index 8 is at 90 degrees (+y)
constexpr int kLevels = 21;     // rings at z = 0, 0.1, ..., 2.0
constexpr double kD0 = 0.05, kLd = 0.6;

// Slot of the ring particle at angle index j and level k.
std::uint32_t ringSlot(int k, int j) {
  return static_cast<std::uint32_t>(k * kRingCount + j);
}

std::unique_ptr<SimulationState> halfSubmergedCylinder(WakeParameters::Ordering ordering) {
  SphParameters sph;
  sph.support_radius = kH;
  sph.spacing = kSpacing;
  sph.dynamic_viscosity = 1.0;
  const Domain box{{-2.0, -2.0, -1.0}, {2.0, 2.0, 3.0}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  BoundaryParticles& b = s->boundary;
  for (int k = 0; k < kLevels; ++k)
    for (int j = 0; j < kRingCount; ++j) {
      const double a = 2.0 * std::numbers::pi * j / kRingCount;
      b.add({kRadius * std::cos(a), kRadius * std::sin(a), kSpacing * k},
            {std::cos(a), std::sin(a), 0.0}, 1);
    }
  for (const double z : {0.0, kHeight})
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        if (i * i + j * j <= 16)
          b.add({kSpacing * i, kSpacing * j, z}, {0.0, 0.0, z > 0.0 ? 1.0 : -1.0}, 1);
  for (std::size_t k = 0; k < b.size(); ++k) {
    b.characteristic_length[k] = 2.0 * kRadius;
    b.volume[k] = 1e-3;
  }
  std::uint32_t id = 0;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 0; k < 10; ++k) {
        const Vec3 x{-1.45 + kSpacing * i, -1.45 + kSpacing * j, 0.05 + kSpacing * k};
        if (std::hypot(x.x, x.y) < kRadius + 0.05) continue;
        s->liquid.add(x, {1.0, 0.0, 0.0}, 1.0, 1000.0, id++);
      }
  s->liquid_grid.build(s->liquid.position);
  WakeParameters& w = wakeState(*s).parameters;
  w.flow_velocity = {1.0, 0.0, 0.0};
  w.section_half_width = kD0;
  w.max_segment_length = kLd;
  w.core_radius = 0.1;
  w.emission_frequency = 5.0;
  w.circulation = WakeParameters::Circulation::kPhysical;
  w.ordering = ordering;
  return s;
}

void expectOpenPolygon(const SimulationState& s, const SeparationResult& sep, std::uint32_t side);

class HalfSubmergedCylinder : public ::testing::TestWithParam<WakeParameters::Ordering> {};

// Every wetted side point on either side (+y: angle index 8, -y: 24; levels z = 0.1 .. 0.8) as
// the separation point s: the polygon must not depend on where along the section s lies.
TEST_P(HalfSubmergedCylinder, SectionBelowTheSurfaceBecomesOneOpenPolygon) {
  auto state = halfSubmergedCylinder(GetParam());
  const SimulationState& s = *state;
  SeparationResult sep;
  detectSeparation(s, 0.0, sep);
  for (const int j : {8, 24})
    for (int k = 1; k <= 8; ++k) {
      SCOPED_TRACE("s = ring particle " + std::to_string(j) + " at z = " + std::to_string(0.1 * k));
      expectOpenPolygon(s, sep, ringSlot(k, j));
    }
}

void expectOpenPolygon(const SimulationState& s, const SeparationResult& sep, std::uint32_t side) {
  const BoundaryParticles& b = s.boundary;
  ASSERT_TRUE(std::binary_search(sep.points.begin(), sep.points.end(), side));
  const Vec3 xs = b.position[side];

  // Brute-force oracle: section particles, beta, and the expected nodes.
  std::vector<Vec3> section;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (std::abs(b.position[k].x - xs.x) < kD0) section.push_back(b.position[k]);
  double beta = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : section)
    for (const Vec3& x : s.liquid.position)
      if (norm(x - p) < kH) beta = std::max(beta, x.z);
  EXPECT_NEAR(beta, 0.95, 1e-12);  // the top liquid layer touches the sides
  std::vector<Vec3> expected;
  for (const Vec3& p : section)
    if (p.z < beta) expected.push_back(p);
  ASSERT_EQ(expected.size(), 29u);  // 2 sides x 10 rings (z = 0 .. 0.9) + 9 on the bottom cap

  FilamentSet out;
  NeighbourLists scratch;
  ASSERT_TRUE(sampleFilament(s, sep, side, out, scratch));
  ASSERT_EQ(out.filamentCount(), 1u);
  const auto nodes = out.nodes(0);
  ASSERT_EQ(nodes.size(), expected.size());
  // Every node is a section particle below beta (node_offset 0), each one exactly once.
  for (const Vec3& p : nodes) {
    EXPECT_LT(std::abs(p.x - xs.x), kD0);
    EXPECT_LT(p.z, beta);
  }
  for (const Vec3& p : expected)
    EXPECT_EQ(std::count(nodes.begin(), nodes.end(), p), 1)
        << "section particle (" << p.x << ", " << p.y << ", " << p.z << ")";

  // Eq. 5: exactly one segment is off, the jump across the dry top between the two sides'
  // highest wet rings; every other segment joins neighbours (<= 1.5 spacings).
  const auto enabled = out.segmentEnabled();
  int off = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec3& a = nodes[k];
    const Vec3& c = nodes[(k + 1) % nodes.size()];
    const double length = norm(c - a);
    if (!enabled[k]) {
      ++off;
      EXPECT_GT(length, kLd);
      EXPECT_NEAR(a.z, 0.9, 1e-12);
      EXPECT_NEAR(c.z, 0.9, 1e-12);
      EXPECT_NEAR(std::abs(a.y - c.y), 2.0 * kRadius, 1e-12);
    } else {
      EXPECT_LE(length, 1.5 * kSpacing)
          << "segment " << k << " from (" << a.y << ", " << a.z << ") to (" << c.y << ", " << c.z
          << ") in the (y, z) plane is enabled but joins no neighbours";
    }
  }
  EXPECT_EQ(off, 1);

  // Orientation: the tangent at the node nearest s agrees with omega_s ~ n_s x v_bar_s. Here
  // n_s = (0, +-1, 0), v_bar_s = (1, 0, 0): omega_s along -+z.
  const Vec3 omega = cross(b.normal[side], sep.mean_relative_velocity[side]);
  ASSERT_GT(norm(omega), 0.99);
  EXPECT_NEAR(std::abs(omega.z), norm(omega), 1e-9);
  const std::size_t k = nearestNode(nodes, xs);
  EXPECT_EQ(nodes[k], xs);
  const Vec3 tangent = nodes[(k + 1) % nodes.size()] - nodes[(k + nodes.size() - 1) % nodes.size()];
  EXPECT_GT(dot(tangent, omega) / (norm(tangent) * norm(omega)), 0.99);
  // Physical mode: Gamma = U_e^2 / (2 f) = 1 / 10 m^2/s.
  EXPECT_NEAR(out.filament(0).circulation, 0.1, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Orderings, HalfSubmergedCylinder,
                         ::testing::Values(WakeParameters::Ordering::kAngle,
                                           WakeParameters::Ordering::kChain),
                         [](const auto& param_info) {
                           return param_info.param == WakeParameters::Ordering::kAngle ? "Angle"
                                                                                       : "Chain";
                         });

// With thinning (node_spacing 0.25 m, as the scene loader's default max(delta, 2 d0) would give
// for coarser sections): the nodes are a subset of the section particles below beta, s among
// them, segments no longer than 0.25 m except the one switched-off jump across the top.
// node_offset moves a node along the horizontal part of its wall normal only: the sides' 20
// nodes move radially out by exactly the offset at their own height; the 9 on the bottom cap
// (normal -z) stay where they are instead of going into the floor.
TEST(FilamentSampling, VertexOffsetIsHorizontalAndKeepsCapVerticesOnTheWall) {
  auto state = halfSubmergedCylinder(WakeParameters::Ordering::kAngle);
  wakeState(*state).parameters.node_offset = 0.1;
  SeparationResult sep;
  detectSeparation(*state, 0.0, sep);
  FilamentSet out;
  NeighbourLists scratch;
  ASSERT_TRUE(sampleFilament(*state, sep, ringSlot(4, 8), out, scratch));
  const auto nodes = out.nodes(0);
  ASSERT_EQ(nodes.size(), 29u);
  int side = 0, cap = 0;
  for (const Vec3& p : nodes) {
    const double r = std::hypot(p.x, p.y);
    EXPECT_GE(p.z, 0.0);
    if (std::abs(r - (kRadius + 0.1)) < 1e-12) {
      ++side;
      EXPECT_NEAR(std::remainder(p.z, kSpacing), 0.0, 1e-12);  // a ring level: moved horizontally
    } else {
      ++cap;
      EXPECT_EQ(p.z, 0.0);
      EXPECT_LE(r, 0.4 + 1e-12);
    }
  }
  EXPECT_EQ(side, 20);
  EXPECT_EQ(cap, 9);
}

TEST(FilamentSampling, ThinnedSectionKeepsTheOneGapAcrossTheTop) {
  auto state = halfSubmergedCylinder(WakeParameters::Ordering::kAngle);
  wakeState(*state).parameters.node_spacing = 0.25;
  const SimulationState& s = *state;
  SeparationResult sep;
  detectSeparation(s, 0.0, sep);
  const std::uint32_t side = ringSlot(5, 8);
  FilamentSet out;
  NeighbourLists scratch;
  ASSERT_TRUE(sampleFilament(s, sep, side, out, scratch));
  const auto nodes = out.nodes(0);
  EXPECT_GE(nodes.size(), 8u);   // 29 particles along 2.8 m of U: at least 2.8 / 0.25 - 3
  EXPECT_LT(nodes.size(), 29u);  // but thinned
  EXPECT_EQ(std::count(nodes.begin(), nodes.end(), s.boundary.position[side]), 1);
  std::size_t off = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    EXPECT_EQ(std::count(nodes.begin(), nodes.end(), nodes[k]), 1);
    EXPECT_TRUE(std::find(s.boundary.position.begin(), s.boundary.position.end(), nodes[k]) !=
                s.boundary.position.end());
    EXPECT_LT(nodes[k].z, 0.95);
    const double length = norm(nodes[(k + 1) % nodes.size()] - nodes[k]);
    if (out.segmentEnabled()[k]) {
      EXPECT_LE(length, 0.25 + 1e-12) << "segment " << k;
    } else {
      ++off;
      EXPECT_GT(length, kLd);
    }
  }
  EXPECT_EQ(off, 1u);
}

// The section particles and beta as their contracts state them, against the brute force above.
TEST(FilamentSampling, SectionParticlesAndSurfaceHeight) {
  auto state = halfSubmergedCylinder(WakeParameters::Ordering::kAngle);
  SimulationState& s = *state;
  const std::uint32_t side = ringSlot(5, 8);
  const std::vector<std::uint32_t> section =
      sectionParticles(s.boundary, side, {1.0, 0.0, 0.0}, kD0);
  // 2 per ring level (+y and -y sides) + 9 on each cap.
  EXPECT_EQ(section.size(), 2u * kLevels + 18u);
  EXPECT_TRUE(std::is_sorted(section.begin(), section.end()));
  std::vector<Vec3> points;
  for (const std::uint32_t k : section) points.push_back(s.boundary.position[k]);
  NeighbourLists scratch;
  EXPECT_NEAR(sectionSurfaceHeight(points, s.liquid, s.liquid_grid, scratch), 0.95, 1e-12);
  // A dry section (only the top cap) has no surface.
  std::vector<Vec3> top;
  for (const Vec3& p : points)
    if (p.z > 1.9) top.push_back(p);
  EXPECT_EQ(sectionSurfaceHeight(top, s.liquid, s.liquid_grid, scratch),
            -std::numeric_limits<double>::infinity());
  // Another body's particles in the same plane are not part of the section.
  s.boundary.add({0.0, 1.0, 0.5}, {0.0, 1.0, 0.0}, 2);
  EXPECT_EQ(sectionParticles(s.boundary, side, {1.0, 0.0, 0.0}, kD0).size(), section.size());
}

}  // namespace
}  // namespace wake
