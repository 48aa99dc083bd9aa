// Symplectic Euler: v += dt a, then x += dt v (the new velocity). Advances state.time and step.
#pragma once

namespace wake {
struct SimulationState;

void integrateSymplecticEuler(SimulationState& state);

}  // namespace wake
