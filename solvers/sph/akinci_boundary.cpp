#include "sph/akinci_boundary.h"

#include "core/simulation_state.h"

namespace wake {

void computeBoundaryVolumes(SimulationState& state) {
  BoundaryParticles& b = state.boundary;
  NeighbourLists lists;
  state.boundary_grid.query(b.position, lists);
  const auto n = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::uint32_t k : lists.of(i)) sum += state.kernel.value(norm(b.position[i] - b.position[k]));
    // sum >= W(0) > 0: b is its own neighbour.
    b.volume[i] = b.known_volume[i] > 0.0 ? b.known_volume[i] : 1.0 / sum;
    b.psi[i] = state.sph.rest_density * b.volume[i];
  }
}

void updateBoundaryNeighbours(SimulationState& state) {
  if (state.boundary_moved) {
    state.boundary_grid.build(state.boundary.position);
    computeBoundaryVolumes(state);
    state.boundary_moved = false;
  }
  state.boundary_grid.query(state.fluid.position, state.boundary_neighbours);
}

}  // namespace wake
