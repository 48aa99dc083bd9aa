// The wake formation region Cv (paper section 4.2; docs/method.md#wake-region-cv): a box that
// starts at the obstacles' upstream side and reaches Lc beyond their downstream side along v0, as
// wide and as high as the obstacles plus a margin. Filaments leaving it are removed; only liquid
// inside it receives induced velocity. All variants use the same Cv, so the wake metrics compare
// alike.
#pragma once

#include "core/boundary_particles.h"
#include "core/simulation_state.h"
#include "core/vec3.h"
#include "synthesis/wake_parameters.h"

namespace wake {

// Cv for the obstacle particles (body != 0) of `boundary` at their current positions: the
// axis-aligned box that holds the obstacles' bounding box B, B shifted by Lc along v0/|v0|, and
// everything between, grown by `margin` (m) on every side. For v0 along an axis this is the
// cuboid of the paper; for other directions the axis-aligned box around that cuboid.
// Returns an empty box (min > max) when there are no obstacle particles.
Domain wakeRegion(const BoundaryParticles& boundary, const Vec3& flow_velocity,
                  double region_length, double margin);

inline bool isEmpty(const Domain& box) {
  return box.min.x > box.max.x;
}

// The weight u' gets at x inside Cv with a taper of `taper` m (WakeParameters::region_taper):
// the product over the horizontal axes x and y of r(q), q = (distance from x to the nearer of
// Cv's two faces on that axis) / taper, r(q) = 3 q^2 - 2 q^3 for q < 1 and 1 beyond: 0 on the
// faces, C1 across them. Vertical faces only: the floor and the surface are handled by images
// (vortex/filament_images.h). 1 everywhere for taper <= 0 (the paper's cut).
double taperWeight(const Domain& region, const Vec3& x, double taper);

}  // namespace wake
