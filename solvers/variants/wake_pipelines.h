// The paper's wake variants (section 4): WCSPH + vortex filament wake synthesis ("filament", the
// paper's "without surface tension"), and the same with CSF surface tension ("filament_st", the
// paper's full method). Stage order per step:
//   SPH forces | [surface tension] | wake synthesis | [channel buffers] time step |
//   filament advection | integration | ... (wcsph_stages.h)
#pragma once

#include "core/pipeline.h"

namespace wake {
struct SimulationState;

Pipeline makeFilamentPipeline(SimulationState& state);
Pipeline makeFilamentSurfaceTensionPipeline(SimulationState& state);
// The vortex particle baseline (Shao et al. 2013, reconstructed;
// synthesis/vortex_particle_stages.h), in the same slots as the filament stages.
Pipeline makeVortexParticlePipeline(SimulationState& state);

}  // namespace wake
