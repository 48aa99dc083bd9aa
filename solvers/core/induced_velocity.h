// The part of a liquid particle's velocity that a stage above the SPH added on top of the SPH
// solution: the wake synthesis's u' (paper Eq. 9; docs/method_choices.md), declared by the wake
// stages and taken out again before the next step's is added. The key lives in core because two
// SPH stages read it when it exists: the viscosity leaves it out of the velocity it smooths
// (fluid.viscosity_on_induced, sph/pressure_viscosity_forces.h), and the start relaxation zeroes
// it if a pipeline was built before the settling. Variants without wake synthesis never declare
// it, so it costs them nothing.
#pragma once

#include "core/particle_fields.h"

namespace wake {

inline constexpr ParticleField<Vec3> kInducedVelocity{
    {"induced_velocity", "m/s",
     "u' that the wake synthesis added in the last step (Eq. 9); velocity - u' is the SPH part",
     kPerFrame | kInCheckpoint}};

}  // namespace wake
