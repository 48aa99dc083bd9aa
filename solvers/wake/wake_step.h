// The start of every wake variant's step, shared so that the variants detect and emit under
// identical rules: take out last step's induced velocity (Eq. 9, METHOD.md section 7), compute
// Cv from the obstacles' current positions, detect separation points (Eq. 4), and decide whether
// this step holds an emission event (the clock: events at k / f, k >= 1; the first step starting
// at or after an event emits once).
#pragma once

#include "core/simulation_state.h"
#include "vortex/separation_detection.h"

namespace wake {

// Returns true when this step emits (and advances state.next_emission_time to the next k / f).
// Sets wake_diagnostics.separation_points and zeroes elements_emitted.
bool beginWakeStep(SimulationState& state, SeparationResult& separation);

}  // namespace wake
