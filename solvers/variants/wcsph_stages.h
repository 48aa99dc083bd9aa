// The WCSPH stages every variant shares (Becker & Teschner 2007 with Akinci 2012 boundaries).
// A variant's pipeline is: appendSphForceStages, then its own stages (wake synthesis, surface
// tension), then appendSphIntegrationStages.
#pragma once

#include <vector>

#include "core/pipeline.h"

namespace wake {
struct SimulationState;
}

namespace wake {

// [obstacle motion,] neighbour search, boundary neighbourhoods, density, equation of state,
// forces. Stages a scene does not need (no moving obstacle) are left out.
void appendSphForceStages(Pipeline& pipeline, const SimulationState& state);
// The same without obstacle motion: neighbour search, boundary neighbourhoods, density,
// [boundary pressure,] equation of state, forces. Also what settling the start runs
// (sph/start_relaxation.h), where the obstacles hold their t = 0 pose.
void appendSphDensityAndForceStages(Pipeline& pipeline, const SimulationState& state);
// [channel buffers,] time step, `after_time_step` (stages that need this step's dt before the
// liquid moves), symplectic Euler, [inflow and outflow,] fault check.
void appendSphIntegrationStages(Pipeline& pipeline, const SimulationState& state,
                                std::vector<Stage> after_time_step = {});

// Plain WCSPH: the two groups above, nothing in between.
Pipeline makeWcsphPipeline(SimulationState& state);

}  // namespace wake
