#include "sph/akinci_boundary.h"

#include "core/simulation_state.h"

namespace wake {

namespace {

// Volumes of the boundary particles in slots [first, first + count).
void computeVolumesOf(SimulationState& state, std::size_t first, std::size_t count) {
  BoundaryParticles& b = state.boundary;
  NeighbourLists lists;
  state.boundary_grid.query({b.position.data() + first, count}, lists);
  const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < n; ++q) {
    const std::size_t i = first + static_cast<std::size_t>(q);
    double sum = 0.0;
    for (std::uint32_t k : lists.of(q))
      sum += state.kernel.value(norm(b.position[i] - b.position[k]));
    // sum >= W(0) > 0: b is its own neighbour.
    b.volume[i] = b.known_volume[i] > 0.0 ? b.known_volume[i] : 1.0 / sum;
    b.psi[i] = state.sph.rest_density * b.volume[i];
  }
}

}  // namespace

void computeBoundaryVolumes(SimulationState& state) {
  computeVolumesOf(state, 0, state.boundary.size());
}

void updateBoundaryNeighbours(SimulationState& state) {
  if (state.boundary_moved) {
    state.boundary_grid.build(state.boundary.position);
    // Static particles keep the volumes of the initial state: only a moving body's neighbourhood
    // (among its own particles, or where it passes another body) can change.
    for (const MovingBody& body : state.moving_bodies)
      computeVolumesOf(state, body.first, body.count);
    state.boundary_moved = false;
  }
  state.boundary_grid.query(state.liquid.position, state.boundary_neighbours);
}

}  // namespace wake
