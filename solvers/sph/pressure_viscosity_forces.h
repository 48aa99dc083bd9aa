// Accelerations of the WCSPH momentum equation, one pass over both neighbour lists:
// - gravity;
// - symmetric pressure term, Becker & Teschner 2007 Eq. 5:
//     a_i -= sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) gradW_ij;
// - Monaghan artificial viscosity, Becker & Teschner 2007 Eq. 9-10:
//     a_i -= sum_j m_j Pi_ij gradW_ij, Pi_ij = -nu v_ij.x_ij / (|x_ij|^2 + 0.01 h^2) for
//     v_ij.x_ij < 0, nu = 2 alpha h c / (rho_i + rho_j);
// - boundary pressure: a_i -= sum_b Psi_b (p_i/rho_i^2 + P_b) gradW_ib, Akinci 2012 Eq. 10
//   with the boundary's own term P_b chosen by SphParameters::boundary_pressure: the ghost
//   pressure p_b / rho_b^2 of sph/boundary_pressure.h (default; energy-conserving), pressure
//   mirroring p_i / rho0^2, or none (Eq. 10 as printed).
// - boundary friction, Akinci 2012 Eq. 11-13: a_i -= sum_b Psi_b Pi_ib gradW_ib with
//   nu = alpha_b h c / (2 rho_i) and the relative velocity v_i - v_b.
// h is the kernel's support radius here (the scene's alpha values are tuned for it).
// Writes state.fluid.acceleration (overwrites).
#pragma once

namespace wake {
struct SimulationState;

void computePressureViscosityForces(SimulationState& state);

}  // namespace wake
