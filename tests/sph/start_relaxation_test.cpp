// Settling of the start lattice (sph/start_relaxation.h): the clock and the initial velocities
// come back as the scene sets them, and the settling moves the liquid downhill in energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "scene_paths.h"
#include "sph/energy_budget.h"
#include "sph/start_relaxation.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

constexpr int kThreads = 1;  // as the other tests here: ctest runs two at once on two cores

// The resting tank on the absolute pressure, whose settling's energy account closes (the
// hydrostatic reference's body force does work of either sign: measured -3.1 J "released" by 1 s
// of settling the shipped tank), with `relaxation_time` s of settling.
nlohmann::json tank(double relaxation_time) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["fluid"]["pressure_reference"] = "absolute";
  doc["time"]["relaxation_time"] = relaxation_time;
  return doc;
}

double maxDisplacementById(const LiquidParticles& a, const LiquidParticles& b) {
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
  EXPECT_EQ(maxDisplacementById(built->liquid, sim.state().liquid), 0.0);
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
  for (const Vec3& v : sim.state().liquid.velocity) {
    ASSERT_EQ(v.x, 0.25);
    ASSERT_EQ(v.y, -0.5);
    ASSERT_EQ(v.z, 0.0);
  }
  // Moved, but by a small fraction of a spacing: settling, not flow.
  const double moved = maxDisplacementById(built->liquid, sim.state().liquid);
  EXPECT_GT(moved, 1e-6);
  EXPECT_LT(moved, 0.2 * scene.sph.spacing);
}

double maxAcceleration(const LiquidParticles& f) {
  double a = 0.0;
  for (const Vec3& x : f.acceleration) a = std::max(a, norm(x));
  return a;
}

// The damped dynamics descends: 1 s of settling takes energy out of the lattice (the lattice left
// to itself at alpha 0 turns it into motion), and the settled liquid starts below the lattice's
// gravitational plus internal energy, much nearer rest: its largest acceleration is a small part
// of the lattice's first one. Measured (gamma 5 1/s, 1 s): 1.37 J released, largest
// acceleration 11.5 m/s^2 against the lattice's 104 (3 s of settling: 1.65 J, 0.85 m/s^2);
// docs/robustness.md "Still water".
TEST(StartRelaxation, SettlingReleasesTheLatticeEnergy) {
  Simulation lattice(parseScene(tank(0.0), "<tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  Simulation settled(parseScene(tank(1.0), "<tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  const StartRelaxationReport& r = settled.relaxation();
  RecordProperty("released_energy", std::to_string(r.released_energy));
  EXPECT_GT(r.released_energy, 1.0);
  lattice.step();
  settled.step();
  const EnergyBudget a = energyBudget(lattice.state()), b = energyBudget(settled.state());
  EXPECT_LT(b.total(), a.total() - 1.0);
  const double a_lattice = maxAcceleration(lattice.state().liquid);
  const double a_settled = maxAcceleration(settled.state().liquid);
  RecordProperty("max_acceleration_lattice", std::to_string(a_lattice));
  RecordProperty("max_acceleration_settled", std::to_string(a_settled));
  RecordProperty("final_max_acceleration", std::to_string(r.final_max_acceleration));
  EXPECT_LT(a_settled, 0.2 * a_lattice);
  // The report's last evaluation is one step before the run's first: the same state, nearly.
  EXPECT_NEAR(r.final_max_acceleration, a_settled, 0.5 * a_settled + 0.1);
}

// The damping rate decides how the settling descends, and is validated as a scene key.
TEST(StartRelaxation, DampingIsAValidatedSceneKey) {
  nlohmann::json doc = tank(0.05);
  EXPECT_EQ(parseScene(doc, "<tank>").relaxation_damping, 5.0);
  doc["time"]["relaxation_damping"] = 0.0;
  EXPECT_THROW(parseScene(doc, "<tank>"), SceneError);
  doc["time"]["relaxation_damping"] = 50.0;
  const SceneConfig strong = parseScene(doc, "<tank>");
  EXPECT_EQ(strong.relaxation_damping, 50.0);
  Simulation weak(parseScene(tank(0.05), "<tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  Simulation heavy(strong, "wcsph", makeDefaultRegistry(), kThreads);
  // Same forces at the first step; after 0.05 s (a few acoustic periods of the tank) the
  // stronger brake has the liquid moving slower and has released a different amount of energy
  // (measured 0.046 J at 50 1/s against 0.035 J at 5: the weakly damped liquid still overshoots).
  RecordProperty("released_gamma_5", std::to_string(weak.relaxation().released_energy));
  RecordProperty("released_gamma_50", std::to_string(heavy.relaxation().released_energy));
  EXPECT_LT(heavy.relaxation().final_max_speed, 0.7 * weak.relaxation().final_max_speed);
  EXPECT_GT(std::abs(heavy.relaxation().released_energy - weak.relaxation().released_energy),
            0.1 * weak.relaxation().released_energy);
}

}  // namespace
}  // namespace wake
