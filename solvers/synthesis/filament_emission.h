// One emission event of the filament variants (paper section 4.1;
// docs/method.md#filament-emission): the separation points are grouped into alpha-slabs along v0
// (per obstacle; width WakeParameters::slabWidth(), 2 d0 on the paper's reading), the one with
// the largest Re_i in each slab is chosen, and one filament is sampled on its section.
#pragma once

#include <cstdint>
#include <vector>

#include "core/neighbour_lists.h"
#include "core/simulation_state.h"
#include "vortex/filament_set.h"
#include "vortex/separation_detection.h"

namespace wake {

// The chosen separation points (boundary slots), one per (obstacle, slab) holding any, in
// ascending (obstacle, slab) order; within a slab the largest Re_i wins, ties to the lower slot.
// Slab k of an obstacle holds the points with floor(e . x / slab_width) = k, e = v0/|v0|.
std::vector<std::uint32_t> pickOnePerSlab(const SeparationResult& separation,
                                          const BoundaryParticles& boundary, const Vec3& e,
                                          double slab_width);

// Samples the filament of separation point s (Fig. 3) with state.wake's d0, Ld, delta, ordering
// and circulation mode, and appends it to `out`. In the physical mode Gamma is multiplied by
// circulation_share (the filament's part of its obstacle's shed circulation in this event).
// Returns false (and adds nothing) when fewer than 3 section particles lie below beta or the
// circulation is 0. Needs this step's liquid grid and `separation` computed on it.
bool sampleFilament(const SimulationState& state, const SeparationResult& separation,
                    std::uint32_t s, FilamentSet& out, NeighbourLists& scratch,
                    double circulation_share = 1.0);

// pickOnePerSlab + sampleFilament for each chosen point; in the physical mode the n filaments
// of one obstacle share its shed circulation (share 1/n each). Returns the filaments added.
std::size_t emitFilaments(const SimulationState& state, const SeparationResult& separation,
                          FilamentSet& out, NeighbourLists& scratch);

}  // namespace wake
