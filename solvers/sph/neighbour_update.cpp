#include "sph/neighbour_update.h"

#include "core/simulation_state.h"

namespace wake {

void updateFluidNeighbours(SimulationState& state) {
  state.fluid_grid.build(state.fluid.position);
  if (state.resort_interval > 0 && state.step % state.resort_interval == 0) {
    state.fluid.permute(state.fluid_grid.zOrder());
    state.fluid_grid.adoptZOrder();
  }
  state.fluid_grid.query(state.fluid.position, state.fluid_neighbours);
}

}  // namespace wake
