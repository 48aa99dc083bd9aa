// Eq. 9 of the paper: the liquid inside the wake region Cv gets the velocity u' induced by the
// wake elements (filaments, Eq. 10; vortex particles) on top of its SPH velocity. The
// superposition does not accumulate from step to step (docs/method.md#superposition-eq-9): by
// default the part added in the last step (the liquid field kInducedVelocity,
// core/induced_velocity.h) is taken out before this step's is added. Shared by every wake
// variant, so that they differ only in what induces u'.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/induced_velocity.h"
#include "core/liquid_particles.h"
#include "core/simulation_state.h"
#include "core/vec3.h"
#include "synthesis/wake_parameters.h"

namespace wake {

// Writes u' (m/s) at each of `points` (m) into `velocities`; both the same size.
using InducedVelocityField = std::function<void(std::span<const Vec3>, std::span<Vec3>)>;

struct SuperpositionWork {
  std::vector<std::uint32_t> slots;  // liquid slots inside Cv
  std::vector<Vec3> points, induced;
};

struct SuperpositionResult {
  std::size_t liquid_in_region = 0;
  double max_induced_speed = 0.0;  // m/s
};

// Step 1 of Eq. 9 each step, before separation detection: kReplace takes the last step's u'_i
// out of v_i (so Eq. 4 and the shed circulation see the SPH velocity alone, not their own
// feedback); kAccumulate leaves v_i alone. Both zero the kInducedVelocity field, which must be
// declared (std::logic_error otherwise; declareWakeOutputs declares it).
void removeInducedVelocity(LiquidParticles& liquid, WakeParameters::Superposition mode);

// Step 2: v_i += u'_i for the liquid inside `region`, u'_i = taperWeight(region, x_i, taper)
// field(x_i) (none when `field` is empty: no wake element alive, no Biot-Savart work);
// liquid.induced_velocity_i = u'_i. taper in m, 0 = cut at Cv's faces (wake_region.h).
SuperpositionResult addInducedVelocity(LiquidParticles& liquid, const Domain& region,
                                       const InducedVelocityField& field, SuperpositionWork& work,
                                       double taper);

// Between evaluations (WakeParameters::evaluation_interval): v_i += saved_i and
// induced_velocity_i = saved_i for the liquid inside `region` (saved: last step's u', one entry
// per particle, taken before removeInducedVelocity); 0 outside it.
SuperpositionResult reapplyInducedVelocity(LiquidParticles& liquid, const Domain& region,
                                           std::span<const Vec3> saved);

}  // namespace wake
