// Eq. 9's superposition bookkeeping (docs/method.md#superposition-eq-9) on three particles, and
// the refinement of filaments (FilamentSet::refine). Velocities and fields use binary-exact numbers
// so that the replace mode must give back the SPH velocity bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "synthesis/induced_velocity_superposition.h"
#include "vortex/biot_savart.h"
#include "vortex/filament_set.h"

namespace wake {
namespace {

// Particles 0 and 1 inside the region [-1, 1]^3, particle 2 outside.
LiquidParticles threeParticles() {
  LiquidParticles f;
  f.add({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0, 1000.0, 0);
  f.add({0.5, 0.0, 0.0}, {0.0, 1.0, 0.0}, 1.0, 1000.0, 1);
  f.add({2.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0, 1000.0, 2);
  f.declare(kInducedVelocity);  // as the wake pipelines declare it
  return f;
}

const Domain kRegion{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};

// u_A(x) = (0.125 + 0.25 x, 0.25, -0.5); u_B = (0, 0, 0.75).
void fieldA(std::span<const Vec3> x, std::span<Vec3> u) {
  for (std::size_t k = 0; k < x.size(); ++k) u[k] = {0.125 + 0.25 * x[k].x, 0.25, -0.5};
}
void fieldB(std::span<const Vec3> x, std::span<Vec3> u) {
  for (std::size_t k = 0; k < x.size(); ++k) u[k] = {0.0, 0.0, 0.75};
}

TEST(InducedVelocitySuperposition, ReplaceTakesLastStepsPartOut) {
  LiquidParticles f = threeParticles();
  const std::vector<Vec3> sph = f.velocity;
  SuperpositionWork work;
  removeInducedVelocity(f, WakeParameters::Superposition::kReplace);
  EXPECT_EQ(f.velocity, sph);  // nothing was added before
  SuperpositionResult r = addInducedVelocity(f, kRegion, fieldA, work, 0.0);
  EXPECT_EQ(r.liquid_in_region, 2u);
  // max |u_A| at particle 1: |(0.25, 0.25, -0.5)| = sqrt(0.375).
  EXPECT_DOUBLE_EQ(r.max_induced_speed, std::sqrt(0.375));
  EXPECT_EQ(f.velocity[0], (Vec3{1.125, 0.25, -0.5}));
  EXPECT_EQ(f.velocity[1], (Vec3{0.25, 1.25, -0.5}));
  EXPECT_EQ(f.velocity[2], sph[2]);  // outside Cv: untouched
  EXPECT_EQ(f.field(kInducedVelocity)[0], (Vec3{0.125, 0.25, -0.5}));
  EXPECT_EQ(f.field(kInducedVelocity)[2], (Vec3{}));

  // Next step: particle 1 has left Cv. Its last u' still comes out; only particle 0 gets u_B.
  f.position[1] = {3.0, 0.0, 0.0};
  removeInducedVelocity(f, WakeParameters::Superposition::kReplace);
  EXPECT_EQ(f.velocity, sph);
  for (const Vec3& u : f.field(kInducedVelocity)) EXPECT_EQ(u, (Vec3{}));
  r = addInducedVelocity(f, kRegion, fieldB, work, 0.0);
  EXPECT_EQ(r.liquid_in_region, 1u);
  EXPECT_EQ(r.max_induced_speed, 0.75);
  EXPECT_EQ(f.velocity[0], (Vec3{1.0, 0.0, 0.75}));
  EXPECT_EQ(f.velocity[1], sph[1]);
  EXPECT_EQ(f.field(kInducedVelocity)[1], (Vec3{}));

  // A hundred steps of the same field: still SPH + one u', never more.
  for (int k = 0; k < 100; ++k) {
    removeInducedVelocity(f, WakeParameters::Superposition::kReplace);
    addInducedVelocity(f, kRegion, fieldB, work, 0.0);
  }
  EXPECT_EQ(f.velocity[0], (Vec3{1.0, 0.0, 0.75}));

  // No wake element alive (empty field): the region is counted, nothing is added.
  removeInducedVelocity(f, WakeParameters::Superposition::kReplace);
  r = addInducedVelocity(f, kRegion, InducedVelocityField{}, work, 0.0);
  EXPECT_EQ(r.liquid_in_region, 1u);
  EXPECT_EQ(r.max_induced_speed, 0.0);
  EXPECT_EQ(f.velocity, sph);
}

TEST(InducedVelocitySuperposition, AccumulateAddsEveryStep) {
  LiquidParticles f = threeParticles();
  const std::vector<Vec3> sph = f.velocity;
  SuperpositionWork work;
  removeInducedVelocity(f, WakeParameters::Superposition::kAccumulate);
  addInducedVelocity(f, kRegion, fieldA, work, 0.0);
  removeInducedVelocity(f, WakeParameters::Superposition::kAccumulate);
  for (const Vec3& u : f.field(kInducedVelocity)) EXPECT_EQ(u, (Vec3{}));  // zeroed, not subtracted
  EXPECT_EQ(f.velocity[0], (Vec3{1.125, 0.25, -0.5}));
  addInducedVelocity(f, kRegion, fieldB, work, 0.0);
  EXPECT_EQ(f.velocity[0], (Vec3{1.125, 0.25, 0.25}));  // SPH + u_A + u_B
  EXPECT_EQ(f.velocity[1], (Vec3{0.25, 1.25, 0.25}));
  EXPECT_EQ(f.velocity[2], sph[2]);
  EXPECT_EQ(f.field(kInducedVelocity)[0], (Vec3{0.0, 0.0, 0.75}));  // this step's part only
  for (int k = 0; k < 100; ++k) {
    removeInducedVelocity(f, WakeParameters::Superposition::kAccumulate);
    addInducedVelocity(f, kRegion, fieldB, work, 0.0);
  }
  EXPECT_EQ(f.velocity[0].z, 0.25 + 100 * 0.75);  // grows linearly under a frozen field
}

std::vector<Vec3> ring(int n, double radius) {
  std::vector<Vec3> p;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    p.push_back({radius * std::cos(a), radius * std::sin(a), 0.0});
  }
  return p;
}

// An octagon of radius 1 m (sides 2 sin(pi/8) = 0.765 m) refined to 0.2 m: every side in
// ceil(0.765 / 0.2) = 4 equal pieces, the old nodes kept at every 4th place; a unit square with
// its side 2 -> 3 switched off: the other sides in 5 pieces, the switched-off one left whole.
TEST(FilamentRefine, PiecesNoLongerThanTheLimitAndDisabledSegmentsKept) {
  FilamentSet set;
  const std::vector<Vec3> octagon = ring(8, 1.0);
  const std::vector<Vec3> square = {{5, 0, 0}, {6, 0, 0}, {6, 1, 0}, {5, 1, 0}};
  set.add(octagon, 1.0, 0.1);
  set.add(square, 2.0, 0.1, std::vector<std::uint8_t>{1, 1, 0, 1});
  const std::size_t added = set.refine(0.2);
  // Octagon: 8 x 4 = 32 nodes; square: 3 enabled sides in 5 pieces (ceil(1 / 0.2)) + 1 = 16.
  EXPECT_EQ(added, 24u + 12u);
  ASSERT_EQ(set.filamentCount(), 2u);
  EXPECT_EQ(set.filament(0).node_count, 32u);
  EXPECT_EQ(set.filament(1).node_count, 16u);
  EXPECT_EQ(set.filament(1).first_node, 32u);
  EXPECT_EQ(set.filament(0).circulation, 1.0);
  EXPECT_EQ(set.filament(1).circulation, 2.0);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(set.nodes(0)[static_cast<std::size_t>(4 * k)], octagon[k]);
  const auto enabled = set.segmentEnabled();
  std::size_t off = 0;
  for (std::size_t f = 0; f < set.filamentCount(); ++f) {
    const Filament& fil = set.filament(f);
    for (std::size_t k = fil.first_node; k < fil.first_node + fil.node_count; ++k) {
      const double length = norm(set.nodes()[set.nextNode(fil, k)] - set.nodes()[k]);
      if (enabled[k]) {
        EXPECT_LE(length, 0.2 + 1e-12) << "filament " << f << " segment " << k;
      } else {
        ++off;
        // The switched-off side, unsplit: (6, 1, 0) -> (5, 1, 0).
        EXPECT_EQ(set.nodes()[k], (Vec3{6, 1, 0}));
        EXPECT_EQ(set.nodes()[set.nextNode(fil, k)], (Vec3{5, 1, 0}));
      }
    }
  }
  EXPECT_EQ(off, 1u);
  EXPECT_EQ(set.refine(0.2 * (1.0 + 1e-9)), 0u);  // nothing left to split
}

// Splitting a straight segment does not change its exact line integral, so the exact-segment
// field is unchanged to rounding; the midpoint rule (Eq. 10) moves towards it.
TEST(FilamentRefine, FieldOfARingNearlyUnchanged) {
  FilamentSet coarse;
  coarse.add(ring(12, 1.0), 0.5, 0.1);
  FilamentSet fine = coarse;
  ASSERT_GT(fine.refine(0.05), 0u);
  std::vector<Vec3> points;
  for (int k = 0; k < 24; ++k) {
    const double a = 0.3 + 2.0 * std::numbers::pi * k / 24.0;
    const double r = 0.2 + 0.1 * (k % 12);  // 0.2 .. 1.3 m from the axis
    points.push_back({r * std::cos(a), r * std::sin(a), 0.15 * (k % 5) - 0.3});
  }
  const BiotSavartOptions exact{BiotSavartMethod::kExactSegment, 1};
  const BiotSavartOptions midpoint{BiotSavartMethod::kMidpoint, 1};
  std::vector<Vec3> u_coarse(points.size()), u_fine(points.size()), m_coarse(points.size()),
      m_fine(points.size());
  inducedVelocity(coarse, points, u_coarse, exact);
  inducedVelocity(fine, points, u_fine, exact);
  inducedVelocity(coarse, points, m_coarse, midpoint);
  inducedVelocity(fine, points, m_fine, midpoint);
  double max_speed = 0.0, exact_change = 0.0, coarse_error = 0.0, fine_error = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    max_speed = std::max(max_speed, norm(u_coarse[k]));
    exact_change = std::max(exact_change, norm(u_fine[k] - u_coarse[k]));
    coarse_error = std::max(coarse_error, norm(m_coarse[k] - u_coarse[k]));
    fine_error = std::max(fine_error, norm(m_fine[k] - u_coarse[k]));
  }
  ASSERT_GT(max_speed, 0.1);
  EXPECT_LT(exact_change, 1e-12 * max_speed);
  EXPECT_LT(fine_error, 0.5 * coarse_error);
  EXPECT_LT(fine_error, 0.01 * max_speed);
}

}  // namespace
}  // namespace wake
