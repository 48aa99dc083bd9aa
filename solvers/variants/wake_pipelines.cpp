#include "variants/wake_pipelines.h"

#include "core/simulation_state.h"
#include "synthesis/filament_wake_stages.h"
#include "synthesis/vortex_particle_stages.h"
#include "synthesis/wake_state.h"
#include "variants/surface_tension_pipeline.h"
#include "variants/wcsph_stages.h"

namespace wake {
namespace {

// Every wake variant's step: the SPH forces (and CSF if asked), the wake method's synthesis, the
// time step, then the method's advection inside the integration stages. What it writes is
// declared first (synthesis/wake_outputs.h).
Pipeline build(SimulationState& state, bool surface_tension, WakeStages wake) {
  Pipeline p;
  declareWakeOutputs(state, wake.elements);
  appendSphForceStages(p, state);
  if (surface_tension) appendSurfaceTensionStage(p, state);
  p.append(std::move(wake.synthesis));
  appendSphIntegrationStages(p, state, {std::move(wake.advection)});
  return p;
}

}  // namespace

Pipeline makeFilamentPipeline(SimulationState& state) {
  return build(state, false, makeFilamentWakeStages());
}

Pipeline makeFilamentSurfaceTensionPipeline(SimulationState& state) {
  return build(state, true, makeFilamentWakeStages());
}

// In the shedding mode the baseline keeps its own clock (WakeParameters::
// vortex_emission_frequency): the street's frequency belongs to the filaments' pattern.
Pipeline makeVortexParticlePipeline(SimulationState& state) {
  WakeState& ws = wakeState(state);
  if (ws.parameters.emission == WakeParameters::Emission::kShedding) {
    ws.parameters.emission_frequency = ws.parameters.vortex_emission_frequency;
    ws.next_emission_time = 1.0 / ws.parameters.emission_frequency;
    SectionValues clock;
    clock.numbers["emission_frequency"] = ws.parameters.emission_frequency;
    state.fields.resolve("wake", clock);
  }
  return build(state, false, makeVortexParticleStages());
}

}  // namespace wake
