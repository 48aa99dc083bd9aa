#include "variants/surface_tension_pipeline.h"

#include "core/simulation_state.h"
#include "surface/csf_surface_tension.h"
#include "variants/wcsph_stages.h"

namespace wake {

void appendSurfaceTensionStage(Pipeline& pipeline, SimulationState& state) {
  // A state built without the component (by hand, in tests) gets the default parameters.
  const auto& params = state.components.get<SurfaceTensionParameters>();
  if (!(params.sigma > 0.0)) return;
  pipeline.append(makeSurfaceTensionStage(params));
  state.fields.add(surfaceParticlesCounter());
}

Pipeline makeWcsphSurfaceTensionPipeline(SimulationState& state) {
  Pipeline p;
  appendSphForceStages(p, state);
  appendSurfaceTensionStage(p, state);
  appendSphIntegrationStages(p, state);
  return p;
}

}  // namespace wake
