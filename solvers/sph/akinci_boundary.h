// Boundary handling of Akinci et al. 2012, "Versatile rigid-fluid coupling for incompressible
// SPH", ACM TOG 31(4): boundary volumes and the liquid -> boundary neighbourhoods. This is the
// "collision detection" column of the paper's Table 1.
#pragma once

namespace wake {
struct SimulationState;

// V_b = 1 / sum_k W_bk over boundary neighbours k, b included (Akinci 2012, Eq. 4), and
// Psi_b = rho0 V_b (Eq. 5); a particle with a known_volume keeps it. Needs state.boundary_grid
// built over the boundary positions.
void computeBoundaryVolumes(SimulationState& state);

// Rebuilds the boundary grid and the moving bodies' volumes when boundary particles moved, then
// lists each liquid particle's boundary neighbours within h. Static volumes come from the initial
// computeBoundaryVolumes().
void updateBoundaryNeighbours(SimulationState& state);

}  // namespace wake
