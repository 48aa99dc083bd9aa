#include "synthesis/wake_step.h"

#include <cmath>

#include "synthesis/induced_velocity_superposition.h"
#include "synthesis/wake_region.h"
#include "synthesis/wake_state.h"

namespace wake {

bool beginWakeStep(SimulationState& s, SeparationResult& separation, std::vector<Vec3>& saved) {
  WakeState& ws = wakeState(s);
  const WakeParameters& w = ws.parameters;
  if (w.evaluation_interval > 1) saved = s.liquid.field(kInducedVelocity);
  removeInducedVelocity(s.liquid, w.superposition);
  ws.region = wakeRegion(s.boundary, w.flow_velocity, w.region_length, w.region_margin);
  // The wake stages run after "boundary neighbourhoods" and before integration.
  detectSeparation(s, w.critical_reynolds, separation, /*boundary_lists_current=*/true);
  ws.diagnostics.separation_points = separation.points.size();
  ws.separation_points = separation.points;
  ws.diagnostics.elements_emitted = 0;
  const double f = w.emission_frequency;
  // A state not made by the scene builder starts its clock at 0; the first event is at 1/f.
  if (ws.next_emission_time <= 0.0) ws.next_emission_time = 1.0 / f;
  if (s.time + 1e-9 / f < ws.next_emission_time) return false;
  ws.next_emission_time = (std::floor(s.time * f + 1e-9) + 1.0) / f;
  return true;
}

bool evaluatesInducedVelocity(const SimulationState& s, bool emitted) {
  const int k = wakeState(s).parameters.evaluation_interval;
  return k <= 1 || emitted || s.step % k == 0;
}

bool reuseInducedVelocity(SimulationState& s, std::span<const Vec3> saved) {
  WakeState& ws = wakeState(s);
  if (evaluatesInducedVelocity(s, ws.diagnostics.elements_emitted > 0)) return false;
  const SuperpositionResult r = reapplyInducedVelocity(s.liquid, ws.region, saved);
  ws.diagnostics.liquid_in_region = r.liquid_in_region;
  ws.diagnostics.max_induced_speed = r.max_induced_speed;
  return true;
}

}  // namespace wake
