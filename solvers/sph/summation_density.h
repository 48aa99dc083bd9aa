// Density by summation over liquid and boundary neighbours (Akinci 2012, Eq. 6):
// rho_i = sum_j m_j W_ij + sum_b Psi_b W_ib. Needs both neighbour lists of this step.
#pragma once

namespace wake {
struct SimulationState;

void computeSummationDensity(SimulationState& state);

}  // namespace wake
