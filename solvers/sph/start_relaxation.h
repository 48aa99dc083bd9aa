// Settling the start lattice before t = 0 (scene key time.relaxation_time).
// Why: a cubic lattice, even compressed hydrostatically, is not the potential-energy minimum of
// WCSPH particles: left alone it rearranges (measured on hydrostatic_quick: the liquid's centre
// of mass sinks 0.44 mm, 0.78 J of its 440 J), and with little viscosity that energy stays as
// particle noise (max speed 0.34 m/s at alpha 0, ever after). Here the liquid is held at rest in
// its container (obstacles at their t = 0 pose, no channel driving) and moved by the SPH forces
// under FIRE (Bitzek et al. 2006, "Structural relaxation made simple", PRL 97 170201), a
// damped dynamics that descends to a minimum of gravitational plus internal energy: the
// velocity is turned towards the force while the power sum m a.v stays positive and set to
// zero when it turns negative. Then time, step count and velocities are reset: the run starts
// from the settled positions with the scene's own initial velocities. Measured on
// hydrostatic_quick (tests/sph/start_relaxation_test.cpp, README "Still water"): 1 s of
// settling takes 0.73 J out, and at alpha 0.01 the maximum speed after the first second drops
// below 0.1 m/s. At alpha 0 it does not reach a minimum close enough: the run still releases
// about 0.4 J as particle noise (max speed near 0.2 m/s).
#pragma once

#include <cstdint>

namespace wake {
struct SimulationState;
class Pipeline;

struct StartRelaxationReport {
  std::int64_t steps = 0;        // SPH steps taken
  std::int64_t quenches = 0;     // steps at which the power turned negative: v set to zero
  double released_energy = 0.0;  // J, drop of gravitational + internal energy
  double final_max_speed = 0.0;  // m/s, before the last reset
};

// Runs `forces` (the variant's density and force stages without obstacle motion or channel
// driving: variants/wcsph_stages.h, appendSphDensityAndForceStages), the time-step control and
// FIRE's integration for `duration` seconds of settling (adaptive or fixed dt as the scene sets),
// then restores each particle's initial velocity (by id), time = 0 and step = 0. duration <= 0
// does nothing. released_energy compares the first and the last force evaluation's densities
// with the positions of the time (the last positions are one step past their densities).
StartRelaxationReport relaxStart(SimulationState& state, const Pipeline& forces, double duration);

}  // namespace wake
