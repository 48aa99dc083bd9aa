// The WCSPH stages every variant shares (Becker & Teschner 2007 with Akinci 2012 boundaries).
// A variant's pipeline is: appendSphForceStages, then its own stages (wake synthesis, surface
// tension), then appendSphIntegrationStages.
#pragma once

#include "core/pipeline.h"

namespace wake {

// neighbour search, boundary neighbourhoods, density, equation of state, forces.
void appendSphForceStages(Pipeline& pipeline);
// time step, symplectic Euler, fault check.
void appendSphIntegrationStages(Pipeline& pipeline);

// Plain WCSPH: the two groups above, nothing in between.
Pipeline makeWcsphPipeline(SimulationState& state);

}  // namespace wake
