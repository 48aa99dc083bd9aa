// Filament nodes and vortex particles are kept out of solids (synthesis/solid_constraint.h).
// Hand-built state: a tank floor at z =
// 0 (walls only below, every other face open) and a vertical cylinder obstacle of radius R = 0.5 m
// at the origin, sampled in rings of 64 every 0.05 m (spacing 0.049 m along a ring), liquid spacing
// 0.1 m. Exact answers: a point below the floor goes to z = 0 with x, y kept; a point inside the
// cylinder within reach of its wall (twice the ring spacing, 0.098 m) goes radially onto the
// sampled face, i.e.
// to within the chord sagitta R (1 - cos(pi / 64)) = 6e-4 m of radius R; points outside both
// stay bit-identical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/induced_velocity.h"
#include "core/simulation_state.h"
#include "synthesis/filament_wake_stages.h"
#include "synthesis/solid_constraint.h"
#include "synthesis/vortex_particle_stages.h"
#include "synthesis/wake_state.h"
#include "vortex/filament_set.h"

namespace wake {
namespace {

constexpr double kRadius = 0.5, kSpacing = 0.1;

std::unique_ptr<SimulationState> floorAndCylinder() {
  SphParameters sph;
  sph.support_radius = 2.0 * kSpacing;
  sph.spacing = kSpacing;
  const Domain box{{-2.0, -2.0, -0.5}, {2.0, 2.0, 2.0}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  s->tank_interior.min.z = 0.0;  // only the floor is a wall
  for (int k = 0; k <= 20; ++k)
    for (int j = 0; j < 64; ++j) {
      const double a = 2.0 * std::numbers::pi * j / 64;
      s->boundary.add({kRadius * std::cos(a), kRadius * std::sin(a), 0.05 * k},
                      {std::cos(a), std::sin(a), 0.0}, 1);
    }
  return s;
}

double radius(const Vec3& x) {
  return std::hypot(x.x, x.y);
}

TEST(SolidConstraint, ClampsBelowTheFloorAndPushesOutOfTheObstacle) {
  auto s = floorAndCylinder();
  std::vector<Vec3> p{
      {1.5, 0.3, -0.07},                                  // below the floor, far from the body
      {0.45 * std::cos(0.3), 0.45 * std::sin(0.3), 0.5},  // 5 cm inside the cylinder
      {0.42 * std::cos(2.0), 0.42 * std::sin(2.0), 0.8},  // 8 cm inside
      {1.0, -1.0, 0.5},                                   // in the liquid
      {0.55, 0.0, 0.3},                                   // 5 cm outside the wall
  };
  const std::vector<Vec3> before = p;
  SolidConstraint c;
  std::vector<std::uint8_t> moved(p.size(), 7);
  EXPECT_EQ(c.apply(p, *s, moved), 3u);
  EXPECT_EQ(moved, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
  std::vector<std::uint8_t> short_flags(2);
  EXPECT_THROW(c.apply(p, *s, short_flags), std::invalid_argument);
  EXPECT_EQ(p[0].z, 0.0);
  EXPECT_EQ(p[0].x, 1.5);
  EXPECT_EQ(p[0].y, 0.3);
  for (int k : {1, 2}) {
    EXPECT_NEAR(radius(p[k]), kRadius, 1e-3) << k;
    EXPECT_EQ(p[k].z, before[k].z) << k;  // the cylinder's normals are horizontal
    // Moved along the nearest particle's normal: the angle changes by at most half the angular
    // spacing of a ring.
    EXPECT_NEAR(std::atan2(p[k].y, p[k].x), std::atan2(before[k].y, before[k].x),
                std::numbers::pi / 64 + 1e-12)
        << k;
  }
  for (int k : {3, 4}) {
    EXPECT_EQ(p[k].x, before[k].x);
    EXPECT_EQ(p[k].y, before[k].y);
    EXPECT_EQ(p[k].z, before[k].z);
  }
  EXPECT_NEAR(c.reach(), 2.0 * 2.0 * kRadius * std::sin(std::numbers::pi / 64), 1e-12);
  // Applying it again changes nothing (already on the faces, within rounding).
  std::vector<Vec3> again = p;
  c.apply(again, *s);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(norm(again[k] - p[k]), 0.0, 1e-12);
}

TEST(SolidConstraint, FollowsAMovingObstacle) {
  auto s = floorAndCylinder();
  // The cylinder is a moving body whose reference placement is 0.5 m upstream (-x) of where it
  // starts: the map is built in the reference frame and must be shifted by the body's offset.
  std::vector<Vec3> reference = s->boundary.position;
  for (Vec3& x : reference) x.x -= 0.5;
  s->moving_bodies.push_back({1, 0, reference.size(), reference, PrescribedPath::rest()});
  SolidConstraint c;
  std::vector<Vec3> p{{0.95, 0.0, 0.5}, {0.45, 0.0, 0.5}};
  EXPECT_EQ(c.apply(p, *s), 1u);  // the first is outside, the second 5 cm inside
  EXPECT_EQ(p[0].x, 0.95);
  EXPECT_NEAR(p[1].x, kRadius, 1e-3);
  // The body moves on by 0.5 m along x: now the first point is inside.
  for (Vec3& x : s->boundary.position) x.x += 0.5;
  p = {{0.95, 0.0, 0.5}};
  EXPECT_EQ(c.apply(p, *s), 1u);
  EXPECT_NEAR(p[0].x, 1.0, 1e-3);
}

TEST(SolidConstraint, NoObstacleNoWallNothingMoves) {
  SphParameters sph;
  sph.support_radius = 0.2;
  sph.spacing = 0.1;
  const Domain box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
  SimulationState s(sph, TimeStepParameters{}, box, box);
  std::vector<Vec3> p{{0.0, 0.0, -0.9}, {5.0, 5.0, 5.0}};  // outside the domain too: no walls
  SolidConstraint c;
  EXPECT_EQ(c.apply(p, s), 0u);
  EXPECT_EQ(p[1].x, 5.0);
}

// The advection stages apply the constraint. Still liquid (0.1 m lattice, z in [0.05, 0.95])
// on a floor at z = 0 whose stored u' is +1 m/s up everywhere: the velocity a wake element moves
// with, v - u', is then 1 m/s down, and one step of dt = 0.1 s from z = 0.05 m would end 5 cm
// below the floor; kept out, it ends exactly on it.
std::unique_ptr<SimulationState> stillLiquidPushedDown() {
  SphParameters sph;
  sph.support_radius = 0.2;
  sph.spacing = 0.1;
  const Domain box{{-1.0, -1.0, -0.5}, {1.0, 1.0, 1.5}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  s->tank_interior.min.z = 0.0;
  std::uint32_t id = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int k = 0; k < 10; ++k)
        s->liquid.add({-0.75 + 0.1 * i, -0.75 + 0.1 * j, 0.05 + 0.1 * k}, {}, 1.0, 1000.0, id++);
  s->liquid.declare(kInducedVelocity).assign(s->liquid.size(), Vec3{0.0, 0.0, 1.0});
  s->liquid_grid.build(s->liquid.position);
  wakeState(*s).region = box;
  wakeState(*s).parameters.core_radius = 0.05;
  s->dt = 0.1;
  return s;
}

TEST(SolidConstraint, FilamentAdvectionKeepsVerticesOnTheFloor) {
  auto s = stillLiquidPushedDown();
  std::vector<Vec3> square{
      {-0.2, -0.2, 0.05}, {0.2, -0.2, 0.05}, {0.2, 0.2, 0.05}, {-0.2, 0.2, 0.05}};
  wakeState(*s).filaments.add(square, 0.01, 0.05);
  wakeState(*s).parameters.node_spacing = 0.0;  // no refinement: the four nodes stay the four nodes
  wakeState(*s).parameters.element_budget =
      0.0;  // no synthesis stage ran, so no liquid in Cv was counted
  makeFilamentWakeStages().advection.run(*s);
  ASSERT_EQ(wakeState(*s).filaments.nodeCount(), 4u);
  for (const Vec3& p : wakeState(*s).filaments.nodes()) EXPECT_EQ(p.z, 0.0);
}

// A vortex particle is absorbed by the wall it reaches (vortex_particle_stages.cpp says why):
// the one carried 5 cm into the floor is removed, the one that ends 5 cm above it stays, moved
// by exactly (v - u') dt = 0.1 m down, its vorticity only decayed (uniform liquid: no stretching).
TEST(SolidConstraint, VortexParticleReachingTheFloorIsAbsorbed) {
  auto s = stillLiquidPushedDown();
  wakeState(*s).vortex_particles.add({0.0, 0.0, 0.05}, {0.0, 0.0, 1.0}, 1e-3, 0.0);
  wakeState(*s).vortex_particles.add({0.1, 0.0, 0.15}, {0.0, 0.0, 2.0}, 1e-3, 0.0);
  wakeState(*s).parameters.element_budget =
      0.0;  // no synthesis stage ran, so no liquid in Cv was counted
  makeVortexParticleStages().advection.run(*s);
  ASSERT_EQ(wakeState(*s).vortex_particles.size(), 1u);
  EXPECT_NEAR(wakeState(*s).vortex_particles.omega[0].z,
              2.0 * std::exp2(-s->dt / wakeState(*s).parameters.vortex_half_life), 1e-12);
  EXPECT_NEAR(wakeState(*s).vortex_particles.position[0].z, 0.05, 1e-12);
}

}  // namespace
}  // namespace wake
