// Settling of the start lattice (sph/start_relaxation.h): the clock and the initial velocities
// come back as the scene sets them, and the settling moves the liquid downhill in energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "runner/scene_config.h"
#include "runner/simulation.h"
#include "scene_paths.h"
#include "sph/energy_budget.h"
#include "sph/start_relaxation.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

constexpr int kThreads = 1;  // as the other tests here: ctest runs two at once on two cores

nlohmann::json tank(double relaxation_time) {
  std::ifstream in(test::scenePath("hydrostatic_quick"));
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["time"]["relaxation_time"] = relaxation_time;
  return doc;
}

double maxDisplacementById(const FluidParticles& a, const FluidParticles& b) {
  std::vector<Vec3> by_id(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) by_id[a.id[i]] = a.position[i];
  double d = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) d = std::max(d, norm(b.position[i] - by_id[b.id[i]]));
  return d;
}

TEST(StartRelaxation, ZeroDurationLeavesTheLatticeAsBuilt) {
  const SceneConfig scene = parseScene(tank(0.0), "<tank>");
  const auto built = buildInitialState(scene);
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), kThreads);
  EXPECT_EQ(sim.relaxation().steps, 0);
  EXPECT_EQ(maxDisplacementById(built->fluid, sim.state().fluid), 0.0);
}

// The liquid settles at rest whatever its initial velocity; the run then starts at t = 0, step
// 0, with the block's velocity on every particle (matched by id: the settling re-sorts).
TEST(StartRelaxation, RestoresClockAndInitialVelocities) {
  nlohmann::json doc = tank(0.1);
  doc["liquid_blocks"][0]["velocity"] = {0.25, -0.5, 0.0};
  const SceneConfig scene = parseScene(doc, "<tank>");
  const auto built = buildInitialState(scene);
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), kThreads);
  const StartRelaxationReport& r = sim.relaxation();
  EXPECT_GT(r.steps, 50);
  EXPECT_EQ(sim.state().time, 0.0);
  EXPECT_EQ(sim.state().step, 0);
  for (const Vec3& v : sim.state().fluid.velocity) {
    ASSERT_EQ(v.x, 0.25);
    ASSERT_EQ(v.y, -0.5);
    ASSERT_EQ(v.z, 0.0);
  }
  // Moved, but by a small fraction of a spacing: settling, not flow.
  const double moved = maxDisplacementById(built->fluid, sim.state().fluid);
  EXPECT_GT(moved, 1e-6);
  EXPECT_LT(moved, 0.2 * scene.sph.spacing);
}

// FIRE descends: 1 s of settling takes energy out of the lattice (measured 0.73 J; the lattice
// left to itself turns 0.78 J of gravitational energy into motion within 2 s at alpha 0), and
// the settled liquid starts below the lattice's gravitational plus internal energy.
TEST(StartRelaxation, SettlingReleasesTheLatticeEnergy) {
  Simulation lattice(parseScene(tank(0.0), "<tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  Simulation settled(parseScene(tank(1.0), "<tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  RecordProperty("released_energy", std::to_string(settled.relaxation().released_energy));
  EXPECT_GT(settled.relaxation().released_energy, 0.5);
  lattice.step();
  settled.step();
  const EnergyBudget a = energyBudget(lattice.state()), b = energyBudget(settled.state());
  EXPECT_LT(b.total(), a.total() - 0.5);
}

}  // namespace
}  // namespace wake
