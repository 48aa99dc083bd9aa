// What the wake variants keep from step to step (paper section 4; docs/method.md, sections
// "Separation detection" to "Filament advection"): their parameters, the alive elements, the
// emission clock, Cv and the separation points of the last step, and what the wake stages did in
// it. A component of SimulationState (core/state_components.h), so that the SPH core carries it
// without depending on the wake; the runner's writer, checkpoint and Python binding reach it
// through wakeState().
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/simulation_state.h"
#include "synthesis/wake_parameters.h"
#include "vortex/filament_set.h"
#include "vortex/vortex_particles.h"

namespace wake {

struct WakeState {
  WakeParameters parameters;         // the scene's "wake" section, resolved by the loader
  FilamentSet filaments;             // alive filaments, nodes in m
  VortexParticles vortex_particles;  // alive vortex particles (vortex particle variant)
  double next_emission_time = 0.0;   // s, time of the next emission event (k / f)
  Domain region{{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}};  // Cv of this step (m); empty: min > max
  WakeDiagnostics diagnostics;                      // what the wake stages did in the last step
  std::vector<std::uint32_t> separation_points;     // boundary slots with Re_i > Re0, last step
};

// The state's wake component, created (default parameters, no elements) on first use.
inline WakeState& wakeState(SimulationState& state) {
  return state.components.get<WakeState>();
}
// Read-only; throws std::logic_error if the state has none (the runner's scene builder gives
// every state one, so a run of any variant has it).
inline const WakeState& wakeState(const SimulationState& state) {
  if (const WakeState* found = state.components.find<WakeState>()) return *found;
  throw std::logic_error("the simulation state has no wake component (synthesis/wake_state.h)");
}

}  // namespace wake
