#include "sph/neighbour_update.h"

#include "core/simulation_state.h"

namespace wake {

void updateLiquidNeighbours(SimulationState& state) {
  state.liquid_grid.build(state.liquid.position);
  if (state.resort_interval > 0 && state.step % state.resort_interval == 0) {
    state.liquid.permute(state.liquid_grid.zOrder());
    state.liquid_grid.adoptZOrder();
  }
  state.liquid_grid.query(state.liquid.position, state.liquid_neighbours);
}

}  // namespace wake
