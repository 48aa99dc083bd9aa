#include "variants/micropolar_pipeline.h"

#include <utility>
#include <vector>

#include "core/simulation_state.h"
#include "turbulence/micropolar.h"
#include "variants/wcsph_stages.h"

namespace wake {

Pipeline makeMicropolarPipeline(SimulationState& state) {
  Pipeline p;
  appendSphForceStages(p, state);
  const MicropolarParameters& params = state.components.get<MicropolarParameters>();
  if (!(params.coupling_viscosity > 0.0)) {
    appendSphIntegrationStages(p, state);
    return p;
  }
  state.liquid.declare(kMicroRotation);  // before the first frame, so that frame 0 has it
  auto [coupling, update] = makeMicropolarStages(params);
  p.append(std::move(coupling));
  std::vector<Stage> after_time_step;
  after_time_step.push_back(std::move(update));
  appendSphIntegrationStages(p, state, std::move(after_time_step));
  return p;
}

}  // namespace wake
