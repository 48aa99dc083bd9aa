// The start of every wake variant's step, shared so that the variants detect and emit under
// identical rules: take out last step's induced velocity (Eq. 9,
// docs/method.md#superposition-eq-9), compute Cv from the obstacles' current positions, detect
// separation points (Eq. 4), and decide whether this step holds an emission event (the clock:
// events at k / f, k >= 1; the first step starting at or after an event emits once).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/pipeline.h"
#include "core/simulation_state.h"
#include "synthesis/wake_outputs.h"
#include "vortex/separation_detection.h"

namespace wake {

// What a wake method (filaments: filament_wake_stages.h; vortex particles:
// vortex_particle_stages.h) gives a pipeline, both in Table 1's "turbulent wake synthesis"
// column: `synthesis` runs after the SPH forces (beginWakeStep, emission, u' on the liquid in
// Cv), `advection` after the time step is chosen (the elements move, leave Cv or the liquid, are
// budgeted). `separation` is the method's last separation result (diagnostics, tests);
// `elements` says which element group the pipeline declares (declareWakeOutputs).
struct WakeStages {
  Stage synthesis;
  Stage advection;
  WakeElements elements = WakeElements::kFilaments;
  std::shared_ptr<const SeparationResult> separation;
};

// Returns true when this step emits (and advances state.next_emission_time to the next k / f).
// Sets wake_diagnostics.separation_points and zeroes elements_emitted.
// `saved` gets last step's u' (the kInducedVelocity field) before it is taken out, for steps that
// reuse it (WakeParameters::evaluation_interval).
bool beginWakeStep(SimulationState& state, SeparationResult& separation, std::vector<Vec3>& saved);

// Whether this step evaluates u' afresh: every evaluation_interval-th step and at an emission.
bool evaluatesInducedVelocity(const SimulationState& state, bool emitted);

// On a step that does not evaluate u' afresh (after beginWakeStep and any emission, judged from
// wake_diagnostics.elements_emitted): gives the liquid in Cv its saved u' back, sets the
// diagnostics, and returns true. Returns false, changing nothing, on an evaluating step.
bool reuseInducedVelocity(SimulationState& state, std::span<const Vec3> saved);

}  // namespace wake
