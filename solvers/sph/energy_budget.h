// The liquid's mechanical energy, the quantity that WCSPH with summation density conserves when
// every force is the gradient of one energy (no viscosity; sph/boundary_pressure.h):
//   E = sum_i m_i (|v_i|^2 / 2 - g.x_i + e(rho_i)) + sum_b (Psi_b / kappa_b) e(rho_b),
// e(rho) = int_rho0^rho p(r) / r^2 dr the specific internal energy of Tait's equation
// (Becker & Teschner 2007 Eq. 6), zero where the pressure is clamped to zero. Joules.
#pragma once

namespace wake {
struct SimulationState;
struct SphParameters;

struct EnergyBudget {
  double kinetic = 0.0;        // J, sum m |v|^2 / 2
  double gravitational = 0.0;  // J, -sum m g.x (zero at the origin)
  double internal = 0.0;       // J, sum m e(rho) over the liquid
  double wall_internal = 0.0;  // J, the boundary particles' ghost energy (kGhost only)
  double total() const { return kinetic + gravitational + internal + wall_internal; }
};

// Specific internal energy of Tait's equation at `density` (J/kg); with clamping (or
// `clamped`), 0 for density <= rho0.
double taitInternalEnergy(double density, const SphParameters& params, bool clamped);

// Reads the state as the last step left it: liquid densities and, for kGhost, the boundary
// densities of that step.
EnergyBudget energyBudget(const SimulationState& state);

}  // namespace wake
