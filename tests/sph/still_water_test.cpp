// Still water at low artificial viscosity (README "Still water"). With pressure mirroring at the
// walls, the resting tank left its domain within 0.54 s at alpha = 0 and 0.89 s at alpha 0.02;
// the ghost boundary pressure (sph/boundary_pressure.h) makes every pressure force the gradient
// of one energy, so the tank's energy stays bounded and the water stays near rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "runner/scene_config.h"
#include "runner/simulation.h"
#include "scene_paths.h"
#include "sph/energy_budget.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

struct RestingRun {
  double max_speed_after_1s = 0.0;  // m/s
  double energy_spread = 0.0;       // J, max - min of the total energy after the first step
  double internal_energy = 0.0;     // J, the liquid's internal energy after the first step
};

RestingRun restingTank(double alpha, double seconds) {
  std::ifstream in(test::scenePath("hydrostatic_quick"));
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["fluid"]["viscosity_alpha"] = alpha;
  doc["fluid"]["boundary_viscosity_alpha"] = alpha;
  doc["time"]["end_time"] = seconds;
  Simulation sim(parseScene(doc, "<resting tank>"), "wcsph", makeDefaultRegistry(), 2);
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
  return r;
}

// alpha = 0: nothing dissipates, so the energy the start releases (the lattice settling, about
// 0.7 J of 440 J) stays as motion; what must not happen is growth. Measured over 10 s: max speed
// 0.23-0.29 m/s, energy spread 0.02 J (adaptive dt). The bound: 1 % of the internal energy
// for the energy, 1 m/s (a thirtieth of c) for the speed.
TEST(StillWater, InviscidTankKeepsItsEnergyForTenSeconds) {
  const RestingRun r = restingTank(0.0, 10.0);
  RecordProperty("max_speed_after_1s", std::to_string(r.max_speed_after_1s));
  RecordProperty("energy_spread", std::to_string(r.energy_spread));
  EXPECT_LT(r.energy_spread, 0.01 * r.internal_energy + 0.05);
  EXPECT_LT(r.max_speed_after_1s, 1.0);
}

// alpha = 0.01: the settling energy is damped; measured max speed after 1 s 0.13 m/s, below
// 0.07 m/s after 2.5 s.
TEST(StillWater, LowViscosityTankComesToRest) {
  const RestingRun r = restingTank(0.01, 10.0);
  RecordProperty("max_speed_after_1s", std::to_string(r.max_speed_after_1s));
  EXPECT_LT(r.max_speed_after_1s, 0.2);
}

}  // namespace
}  // namespace wake
