// What the wake variants write, declared once (core/field_table.h): the liquid's u'
// (kInducedVelocity, checkpointed), the per-step counters of WakeDiagnostics, the separation
// points of each frame, and the element group of the wake method (`filaments` or
// `vortex_particles`, with the emission clock in its checkpointed columns). The HDF5 writer,
// the checkpoint and the Python binding read these declarations; nothing else names them.
#pragma once

#include <vector>

#include "core/field_table.h"
#include "core/simulation_state.h"
#include "synthesis/wake_state.h"

namespace wake {

// The element model of a wake method (synthesis/wake_step.h's WakeStages says which it uses).
enum class WakeElements { kFilaments, kVortexParticles };

// The step counters of a method's pipeline: the ones every wake method has (separation points,
// elements emitted, liquid in Cv, max |u'|), then the method's own, read from
// wakeState(state).diagnostics.
std::vector<StepCounter> wakeCounters(WakeElements elements);

// Declares on `state` everything a wake method's pipeline writes (see the top of this file).
void declareWakeOutputs(SimulationState& state, WakeElements elements);

// The element groups' columns (copies), as the frame and the checkpoint store them:
// filaments: nodes (M, 3) m, segment_enabled (M,), then per filament first, count (node
// indices), circulation (m^2/s), core_radius (m); vortex particles: positions (P, 3) m,
// vorticity (P, 3) 1/s, volume (P,) m^3, birth_time (P,) s (checkpoint only). Both end with
// next_emission_time (1,) s (checkpoint only).
std::vector<NamedColumn> filamentColumns(const WakeState& ws);
std::vector<NamedColumn> vortexParticleColumns(const WakeState& ws);

}  // namespace wake
