#include "variants/surface_tension_pipeline.h"

#include "core/simulation_state.h"
#include "surface/csf_surface_tension.h"
#include "variants/wcsph_stages.h"

namespace wake {

void appendSurfaceTensionStage(Pipeline& pipeline, const SimulationState& state) {
  if (state.surface_tension.sigma > 0.0)
    pipeline.append(makeSurfaceTensionStage(state.surface_tension));
}

Pipeline makeWcsphSurfaceTensionPipeline(SimulationState& state) {
  Pipeline p;
  appendSphForceStages(p, state);
  appendSurfaceTensionStage(p, state);
  appendSphIntegrationStages(p, state);
  return p;
}

}  // namespace wake
