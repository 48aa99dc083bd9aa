// Turns a scene description into the initial simulation state: liquid lattice, tank walls.
#pragma once

#include <memory>
#include <vector>

#include "core/simulation_state.h"
#include "runner/scene_config.h"

namespace wake {

// Cell-centred lattice coordinates along one axis: lo + (k + 1/2) d for the whole steps d of
// about `spacing` that fit in [lo, hi], plus outside_lo / outside_hi more beyond each end.
std::vector<double> wallAxisCoordinates(double lo, double hi, double spacing, int outside_lo,
                                        int outside_hi);

// Appends the tank's wall particles (body 0) to `boundary`.
void sampleTankWalls(const Tank& tank, double spacing, BoundaryParticles& boundary);

// Appends a block's liquid particles with mass rho0 s^3; ids continue from fluid.size().
void fillLiquidBlock(const LiquidBlock& block, const SphParameters& sph, FluidParticles& fluid);

std::unique_ptr<SimulationState> buildInitialState(const SceneConfig& scene);

}  // namespace wake
