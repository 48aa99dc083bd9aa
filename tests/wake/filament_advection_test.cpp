// Advection of filament nodes (docs/method.md#filament-advection; WakeParameters::self_induction):
// nodes move with the interpolated SPH velocity, plus the filaments' own induced velocity only when
// self_induction is on ("rings then travel by themselves"). A ring (radius 0.3 m, 48 nodes,
// Gamma = 0.05 m^2/s, delta = 0.05 m) sits in still liquid (0.05 m lattice, 1.2 m cube, zero
// acceleration) inside Cv; one synthesis + advection step of dt = 0.01 s. The still liquid has
// no SPH velocity, so without self-induction the ring must stay; with it, it moves by the
// Biot-Savart velocity at its nodes times dt, once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/simulation_state.h"
#include "synthesis/filament_wake_stages.h"
#include "synthesis/wake_state.h"
#include "vortex/biot_savart.h"

namespace wake {
namespace {

std::unique_ptr<SimulationState> ringInStillLiquid(bool self_induction) {
  SphParameters sph;
  sph.support_radius = 0.1;
  sph.spacing = 0.05;
  const Domain box{{-2.5, -1.5, -1.5}, {3.5, 1.5, 1.5}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  std::uint32_t id = 0;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j)
      for (int k = 0; k < 24; ++k)
        s->liquid.add({-0.575 + 0.05 * i, -0.575 + 0.05 * j, -0.575 + 0.05 * k}, {}, 0.125, 1000.0,
                      id++);
  // One dry obstacle particle upstream defines Cv: x in [-2, 3], y and z in [-1, 1].
  s->boundary.add({-1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1);
  s->boundary.characteristic_length[0] = 1.0;
  s->liquid_grid.build(s->liquid.position);
  WakeParameters& w = wakeState(*s).parameters;
  w.flow_velocity = {1.0, 0.0, 0.0};
  w.critical_reynolds = 1e12;
  w.region_length = 3.0;
  w.region_margin = 1.0;
  w.section_half_width = 0.025;
  w.core_radius = 0.05;
  w.self_induction = self_induction;
  wakeState(*s).next_emission_time = 1e9;  // no emission
  std::vector<Vec3> nodes;
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 48;
    nodes.push_back({0.3 * std::cos(a), 0.3 * std::sin(a), 0.0});
  }
  wakeState(*s).filaments.add(nodes, 0.05, 0.05);
  s->dt = 0.01;
  return s;
}

// Mean node displacement along the ring's axis (z) in one step, and the ring's own Biot-Savart
// velocity along z at its nodes (the same quadrature the stage uses), m and m/s.
void stepOnce(bool self_induction, double& displacement, double& self_speed) {
  auto s = ringInStillLiquid(self_induction);
  const std::vector<Vec3> before(wakeState(*s).filaments.nodes().begin(),
                                 wakeState(*s).filaments.nodes().end());
  std::vector<Vec3> u(before.size());
  inducedVelocity(wakeState(*s).filaments, before, u);
  self_speed = 0.0;
  for (const Vec3& v : u) self_speed += v.z / static_cast<double>(u.size());
  WakeStages stages = makeFilamentWakeStages();
  declareWakeOutputs(*s, stages.elements);  // what the filament pipeline declares
  stages.synthesis.run(*s);
  ASSERT_GT(wakeState(*s).diagnostics.liquid_in_region, 13000u);
  ASSERT_GT(wakeState(*s).diagnostics.max_induced_speed, 0.0);
  stages.advection.run(*s);
  ASSERT_EQ(wakeState(*s).filaments.filamentCount(), 1u);
  ASSERT_EQ(wakeState(*s).filaments.nodeCount(), before.size());
  displacement = 0.0;
  for (std::size_t k = 0; k < before.size(); ++k)
    displacement +=
        (wakeState(*s).filaments.nodes()[k].z - before[k].z) / static_cast<double>(before.size());
}

TEST(FilamentAdvection, RingInStillLiquidMovesOnlyBySelfInduction) {
  double off = 0.0, on = 0.0, self_speed = 0.0;
  stepOnce(false, off, self_speed);
  stepOnce(true, on, self_speed);
  const double expected = self_speed * 0.01;
  std::printf(
      "ring's own velocity along its axis %.4e m/s; one step of 0.01 s moved it %.4e m without "
      "and %.4e m with self-induction (expected 0 and %.4e m)\n",
      self_speed, off, on, expected);
  ASSERT_GT(std::abs(expected), 1e-4);
  EXPECT_LT(std::abs(off), 0.05 * std::abs(expected));
  EXPECT_NEAR(on, expected, 0.1 * std::abs(expected));
}

}  // namespace
}  // namespace wake
