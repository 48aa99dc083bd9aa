// Liquid-liquid neighbourhoods for the step (Ihmsen et al. 2011): rebuild the Z-order grid,
// every `resort_interval` steps re-order all liquid arrays by it, then list neighbours within h.
#pragma once

namespace wake {
struct SimulationState;

void updateLiquidNeighbours(SimulationState& state);

}  // namespace wake
