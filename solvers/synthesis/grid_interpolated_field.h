// A cheaper evaluation of an induced-velocity field (Eq. 10 or the vortex blob sum) for many
// points: evaluate it exactly on the nodes of a lattice of spacing g over the points' bounding
// box, then interpolate trilinearly to each point. The cost drops from (points x elements) to
// (lattice nodes x elements) + points; the error grows with g / delta (the field varies on the
// scale of the core radius delta near a filament). The speed-accuracy trade is measured in
// tests/wake and reported in the README; "direct" evaluation stays the default.
#pragma once

#include "synthesis/induced_velocity_superposition.h"

namespace wake {

// Returns a field that evaluates `exact` on the lattice (spacing > 0, m) and interpolates.
// The lattice is rebuilt on every call from the points given, so it follows the liquid.
InducedVelocityField gridInterpolated(InducedVelocityField exact, double spacing);

}  // namespace wake
