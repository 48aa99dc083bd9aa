// Tait equation of state (Becker & Teschner 2007, Eq. 6): p = B ((rho/rho0)^gamma - 1),
// B = rho0 c^2 / gamma. With clamping, negative pressure is set to zero, which removes the
// tensile pull of the density deficit at a free surface.
#pragma once

namespace wake {
struct SimulationState;
struct SphParameters;

// B = rho0 c^2 / gamma, Pa.
double taitStiffness(const SphParameters& params);
double taitPressure(double density, const SphParameters& params);
void computeTaitPressure(SimulationState& state);

}  // namespace wake
