// The SPH velocity of the liquid at arbitrary points (filament nodes), Shepard-normalised:
// u(x) = sum_j V_j W(x - x_j) (v_j + dt a_j) / sum_j V_j W(x - x_j), V_j = m_j / rho_j, over
// liquid j within h. v_j + dt a_j is the velocity symplectic Euler moves j with in this step, so
// a node moves like the liquid around it. Only liquid enters: boundary particles of a no-slip
// wall would pull a node born on the wall to rest there (docs/method.md#filament-advection).
#pragma once

#include <cstdint>
#include <span>

#include "core/liquid_particles.h"
#include "core/neighbour_lists.h"
#include "core/neighbour_search.h"
#include "core/smoothing_kernel.h"
#include "core/vec3.h"

namespace wake {

// points, velocities: M entries each (m, m/s); wet: M flags, 1 where any liquid lies within h
// (velocities[k] is 0 where wet[k] is 0). liquid_grid must be built over liquid.position.
// subtract: empty, or one velocity per liquid particle taken off v_j first; the wake stages
// pass the kInducedVelocity field, so that wake elements move with the SPH velocity and not also
// with the u' they themselves put into the liquid (that moved a ring in still water by its own
// field with self-induction off, and twice over with it on).
void sampleLiquidVelocity(std::span<const Vec3> points, const LiquidParticles& liquid,
                          const NeighbourSearch& liquid_grid, const SmoothingKernel& kernel,
                          double dt, std::span<Vec3> velocities, std::span<std::uint8_t> wet,
                          NeighbourLists& scratch, std::span<const Vec3> subtract = {});

}  // namespace wake
