// Sampling a vortex filament on an obstacle section (paper section 4.1, Fig. 3, Eq. 5;
// docs/method.md#filament-sampling-fig-3-eq-5). At separation point s, plane alpha_s passes through
// s with normal e = v0/|v0|; plane beta is horizontal at the highest liquid particle touching the
// section (the free surface there). The filament's nodes are the obstacle's boundary particles
// within d0 of alpha_s and below beta, ordered into a closed polygon; segments longer than Ld are
// switched off (Eq. 5), which removes the segment that would jump across the part of the section
// above the surface. Positions in m. z is up (gravity along -z).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/boundary_particles.h"
#include "core/liquid_particles.h"
#include "core/neighbour_lists.h"
#include "core/neighbour_search.h"
#include "core/vec3.h"
#include "synthesis/wake_parameters.h"

namespace wake {

// Boundary slots b of the same body as s with |e . (x_b - x_s)| < d0, ascending. e: unit normal
// of alpha_s; d0 > 0 in m.
std::vector<std::uint32_t> sectionParticles(const BoundaryParticles& boundary, std::uint32_t s,
                                            const Vec3& e, double d0);

// Height of plane beta, m: the largest z of the liquid particles within h (the grid's radius) of
// any of `section` (positions), or -infinity when none is wetted. `liquid_grid` must be built
// over `liquid.position`; `scratch` is work space.
double sectionSurfaceHeight(std::span<const Vec3> section, const LiquidParticles& liquid,
                            const NeighbourSearch& liquid_grid, NeighbourLists& scratch);

// A permutation of 0..points.size()-1 visiting `points` (m) once each around a closed polygon
// in the plane with normal e (unit):
//  kAngle: ascending angle around the points' centroid, projected onto the plane (ties by index);
//  kChain: nearest-neighbour chaining (always on to the nearest unvisited point, ties by
//    index) from points[start], then once more from the point after that chain's longest jump,
//    an end of the arc when the section is cut open by the free surface, so that the arc is
//    walked from one end to the other. The result need not begin at `start`.
std::vector<std::size_t> orderPolygon(std::span<const Vec3> points, const Vec3& e,
                                      WakeParameters::Ordering ordering, std::size_t start);

// Reverses `nodes` (a closed polygon) in place when its tangent at node k, p_k+1 - p_k-1, points
// against `direction`; returns true if it did. Needs >= 3 nodes.
bool orientPolygon(std::vector<Vec3>& nodes, std::size_t k, const Vec3& direction);

// The closed polygon `nodes` thinned greedily: starting at node `start` (kept), walk along the
// polygon and keep the farthest next node still within `spacing` (m) of the last kept one (or
// the very next node if it is farther). Every kept node is one of `nodes`, in the same cyclic
// order, starting with nodes[start]; segments are <= spacing except where two neighbours of the
// input are farther apart. Returns nodes unchanged when fewer than 4.
std::vector<Vec3> decimatePolygon(std::span<const Vec3> nodes, std::size_t start, double spacing);

// Index of the node nearest to x (the first of equals). nodes must not be empty.
std::size_t nearestNode(std::span<const Vec3> nodes, const Vec3& x);

}  // namespace wake
