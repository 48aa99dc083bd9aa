#include "variants/wake_pipelines.h"

#include "core/simulation_state.h"
#include "variants/surface_tension_pipeline.h"
#include "variants/wcsph_stages.h"
#include "wake/filament_wake_stages.h"
#include "wake/vortex_particle_stages.h"

namespace wake {
namespace {

Pipeline build(SimulationState& state, bool surface_tension) {
  Pipeline p;
  appendSphForceStages(p, state);
  if (surface_tension) appendSurfaceTensionStage(p, state);
  FilamentWakeStages wake = makeFilamentWakeStages();
  p.append(std::move(wake.synthesis));
  appendSphIntegrationStages(p, state, {std::move(wake.advection)});
  return p;
}

}  // namespace

Pipeline makeFilamentPipeline(SimulationState& state) {
  return build(state, false);
}

Pipeline makeFilamentSurfaceTensionPipeline(SimulationState& state) {
  return build(state, true);
}

Pipeline makeVortexParticlePipeline(SimulationState& state) {
  Pipeline p;
  appendSphForceStages(p, state);
  VortexParticleStages wake = makeVortexParticleStages();
  p.append(std::move(wake.synthesis));
  appendSphIntegrationStages(p, state, {std::move(wake.advection)});
  return p;
}

}  // namespace wake
