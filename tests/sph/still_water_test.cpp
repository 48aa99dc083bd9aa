// Still water at low artificial viscosity (docs/robustness.md "Still water"). With pressure
// mirroring at the walls, the resting tank left its domain within 0.54 s at alpha = 0 and 0.89 s at
// alpha 0.02; the ghost boundary pressure (sph/boundary_pressure.h) makes every pressure force the
// gradient of one energy, so the tank's energy stays bounded and the water stays near rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "sph/energy_budget.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// One thread: these runs take seconds each and CTest runs two tests at once on two cores, where
// two-thread runs wait at every barrier for a descheduled thread (measured: 7 min instead of
// 40 s). Results do not depend on the thread count
// (DamBreak.ResultsAreIdenticalForOneAndTwoThreads).
constexpr int kThreads = 1;

struct RestingRun {
  double max_speed_after_1s = 0.0;  // m/s
  double energy_spread = 0.0;       // J, max - min of the total energy after the first step
  double internal_energy = 0.0;     // J, the liquid's internal energy after the first step
  double final_kinetic = 0.0;       // J, at the end of the run
};

// `doc` run for `seconds` at artificial viscosity alpha (liquid and boundary).
RestingRun restingRun(nlohmann::json doc, double alpha, double seconds) {
  doc["fluid"]["viscosity_alpha"] = alpha;
  doc["fluid"]["boundary_viscosity_alpha"] = alpha;
  doc["time"]["end_time"] = seconds;
  Simulation sim(parseScene(doc, "<resting tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  sim.step();
  const EnergyBudget first = energyBudget(sim.state());
  RestingRun r;
  r.internal_energy = first.internal;
  double lo = first.total(), hi = lo;
  while (sim.state().time < seconds) {
    sim.step();
    const double e = energyBudget(sim.state()).total();
    lo = std::min(lo, e), hi = std::max(hi, e);
    if (sim.state().time > 1.0)
      r.max_speed_after_1s = std::max(r.max_speed_after_1s, sim.state().stats.max_speed);
  }
  r.energy_spread = hi - lo;
  r.final_kinetic = energyBudget(sim.state()).kinetic;
  return r;
}

// hydrostatic_quick with the pressure force on the absolute pressure, where the energy budget
// closes (the hydrostatic reference's body force is not the gradient of the internal energy
// counted), `relaxation_time` s of settling and the given kernel.
RestingRun restingTank(double alpha, double seconds, double relaxation_time = 0.0,
                       const char* kernel = "cubic_spline") {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["fluid"]["pressure_reference"] = "absolute";
  doc["time"]["relaxation_time"] = relaxation_time;
  doc["discretisation"]["kernel"] = kernel;
  return restingRun(doc, alpha, seconds);
}

// alpha = 0: nothing dissipates, so the energy the start releases (the lattice settling, about
// 0.7 J of the tank's 440 J) stays as motion; what must not happen is growth. Measured over 3 s:
// energy spread 0.074 J (symplectic Euler's error at the adaptive dt), max speed after 1 s
// 0.34 m/s; run to 10 s: spread 0.35 J. With mirroring the tank gains 116 J in 0.3 s. CI runs
// 3 s (the 10 s run takes minutes); bounds: 1 J, and 1 m/s (a thirtieth of c).
// Then alpha = 0 after 3 s of settling (sph/start_relaxation.h): the settled liquid holds far less
// energy to turn into motion. Measured over 10 s (docs/robustness.md "Still water"): kinetic energy
// 0.044 J at 10 s, energy spread 0.0014 J, per-second maximum speed 0.07-0.2 m/s. CI runs 3 s of
// each; bounds: a quarter of the lattice run's kinetic energy, 0.25 m/s and the same 1 J of spread.
TEST(StillWater, InviscidTankKeepsItsEnergy) {
  const RestingRun r = restingTank(0.0, 3.0);
  RecordProperty("max_speed_after_1s", std::to_string(r.max_speed_after_1s));
  RecordProperty("energy_spread", std::to_string(r.energy_spread));
  RecordProperty("final_kinetic", std::to_string(r.final_kinetic));
  EXPECT_LT(r.energy_spread, 1.0);
  EXPECT_LT(r.max_speed_after_1s, 1.0);

  const RestingRun settled = restingTank(0.0, 3.0, 3.0);
  RecordProperty("final_kinetic_settled", std::to_string(settled.final_kinetic));
  RecordProperty("max_speed_after_1s_settled", std::to_string(settled.max_speed_after_1s));
  RecordProperty("energy_spread_settled", std::to_string(settled.energy_spread));
  EXPECT_LT(settled.final_kinetic, 0.25 * r.final_kinetic);
  EXPECT_LT(settled.max_speed_after_1s, 0.25);
  EXPECT_LT(settled.energy_spread, 1.0);

  // The same settled start with the Wendland C2 kernel (discretisation.kernel; no pairing
  // instability, core/smoothing_kernel.h): the settling releases 0.16 J instead of 1.65 J and the
  // inviscid tank stays still. Measured over 10 s (docs/robustness.md "Still water"): max speed
  // after 1 s 0.051 m/s, every step (per second 0.055 0.051 0.046 0.041 0.045 0.037 0.038 0.038
  // 0.041 0.037 0.026), energy spread < 0.0001 J, kinetic energy 0.0023 J at 10 s; the cubic
  // spline's 0.204 m/s and 0.044 J. Bounds: the resting tank's 0.1 m/s (docs/robustness.md), and a
  // quarter of the cubic spline's settled kinetic energy.
  const RestingRun wendland = restingTank(0.0, 3.0, 3.0, "wendland_c2");
  RecordProperty("max_speed_after_1s_wendland", std::to_string(wendland.max_speed_after_1s));
  RecordProperty("final_kinetic_wendland", std::to_string(wendland.final_kinetic));
  EXPECT_LT(wendland.max_speed_after_1s, 0.1);
  EXPECT_LT(wendland.final_kinetic, 0.25 * settled.final_kinetic);
  EXPECT_LT(wendland.energy_spread, 0.1);
}

// alpha = 0.01: the settling energy is damped, and settling the start lattice first
// (time.relaxation_time, sph/start_relaxation.h) takes most of it out before t = 0. With the
// absolute pressure, max speed after 1 s, every step: 0.157 m/s from the lattice over 5 s; 0.088
// m/s over 10 s after 3 s of settling (1 s leaves the tank sloshing: 0.124). As shipped (the
// pressure force on p - p_ref with its level at the still surface, 0.25 s of settling): 0.011
// m/s over 5 s (per second 0.081 0.005 0.004 0.011 0.008 0.005; without the settling 0.179, with
// the absolute pressure 0.138).
// python3 -m experiments.matrix.run_low_viscosity hydrostatic_quick --alpha 0.01 --time 5
// --every-step --threads 1 [--pressure-reference absolute] [--relaxation S];
// docs/robustness.md "Still water". CI runs 3 s of each.
TEST(StillWater, LowViscosityTankComesToRest) {
  const RestingRun lattice = restingTank(0.01, 3.0);
  const RestingRun settled = restingTank(0.01, 3.0, 3.0);
  const RestingRun shipped = restingRun(test::sceneDocument("hydrostatic_quick"), 0.01, 3.0);
  RecordProperty("max_speed_after_1s", std::to_string(lattice.max_speed_after_1s));
  RecordProperty("max_speed_after_1s_settled", std::to_string(settled.max_speed_after_1s));
  RecordProperty("max_speed_after_1s_shipped", std::to_string(shipped.max_speed_after_1s));
  EXPECT_LT(lattice.max_speed_after_1s, 0.2);
  EXPECT_LT(settled.max_speed_after_1s, 0.1);  // the resting tank's bound
  EXPECT_LT(settled.max_speed_after_1s, 0.7 * lattice.max_speed_after_1s);
  EXPECT_LT(shipped.max_speed_after_1s, 0.05);
  EXPECT_LT(shipped.max_speed_after_1s, 0.5 * settled.max_speed_after_1s);
}

// Still water around an obstacle: cylinder_still_quick (the quick static cylinder's tank, body
// and depth, no channel) at alpha 0.01, half the shipped value. As shipped (1 s of settling; the
// loader puts the hydrostatic reference's level at the still surface of a scene that drives no
// flow) max speed after 1 s, every step, over 5 s: 0.128 m/s (per second 0.152 0.128 0.112 0.073
// 0.043 0.034). Each half of that alone leaves the water moving: the level one support radius
// lower (where a scene with flow has it) 0.859 m/s; no settling 0.636 m/s; neither 0.88 m/s
// (python3 -m experiments.matrix.run_low_viscosity cylinder_static_quick --alpha 0.01 --still
// --time 5 --every-step --threads 1 [--still-surface-z 1.5] [--relaxation 1]). CI runs 3 s of
// three; bound: 0.5 m/s, and each half alone above it.
TEST(StillWater, WaterAroundTheQuickCylinderComesToRest) {
  const nlohmann::json doc = test::sceneDocument("cylinder_still_quick");
  const RestingRun shipped = restingRun(doc, 0.01, 3.0);
  nlohmann::json lower = doc;
  lower["fluid"]["still_surface_z"] = 1.5 - 0.5;
  const RestingRun lower_level = restingRun(lower, 0.01, 3.0);
  nlohmann::json unsettled = doc;
  unsettled["time"]["relaxation_time"] = 0.0;
  const RestingRun lattice = restingRun(unsettled, 0.01, 3.0);
  RecordProperty("max_speed_after_1s", std::to_string(shipped.max_speed_after_1s));
  RecordProperty("max_speed_after_1s_lower_level", std::to_string(lower_level.max_speed_after_1s));
  RecordProperty("max_speed_after_1s_unsettled", std::to_string(lattice.max_speed_after_1s));
  EXPECT_LT(shipped.max_speed_after_1s, 0.5);
  EXPECT_GT(lower_level.max_speed_after_1s, 0.5);
  EXPECT_GT(lattice.max_speed_after_1s, 0.5);
}

}  // namespace
}  // namespace wake

namespace wake {
namespace {

// The obstacle scenes at alpha = 0.01, half their shipped 0.02 (with pressure mirroring the
// static cylinder left its domain at 4.1 s at 0.02).
// Each runs its whole scene time; measured max speed sampled every 0.5 s 2.62-3.06 (static
// cylinder), 2.38-2.97 (bunny), 2.27-2.63 m/s (towed cylinder) at v0 = 1.5 m/s
// (experiments/matrix/run_low_viscosity.py SCENE --alpha 0.01). Bound: 4 v0, far below a blow-up.
class ObstacleSceneAtLowViscosity : public testing::TestWithParam<const char*> {};

TEST_P(ObstacleSceneAtLowViscosity, RunsItsWholeSceneTime) {
  nlohmann::json doc = test::sceneDocument(GetParam());
  doc["fluid"]["viscosity_alpha"] = 0.01;
  doc["fluid"]["boundary_viscosity_alpha"] = 0.01;
  const SceneConfig scene = parseScene(doc, test::scenePath(GetParam()));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), kThreads);
  double max_speed = 0.0;
  while (sim.state().time < scene.end_time) {
    ASSERT_NO_THROW(sim.step()) << "t = " << sim.state().time;
    max_speed = std::max(max_speed, sim.state().stats.max_speed);
  }
  RecordProperty("max_speed", std::to_string(max_speed));
  EXPECT_LT(max_speed, 4.0 * 1.5);
}

INSTANTIATE_TEST_SUITE_P(QuickScenes, ObstacleSceneAtLowViscosity,
                         testing::Values("cylinder_static_quick", "bunny_quick",
                                         "cylinder_moving_quick"));

}  // namespace
}  // namespace wake
