#include "sph/symplectic_euler.h"

#include "core/simulation_state.h"

namespace wake {

void integrateSymplecticEuler(SimulationState& state) {
  LiquidParticles& f = state.liquid;
  const double dt = state.dt;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    f.velocity[i] += f.acceleration[i] * dt;
    f.position[i] += f.velocity[i] * dt;
  }
  state.time += dt;
  state.step += 1;
}

}  // namespace wake
