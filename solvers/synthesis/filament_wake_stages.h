// The turbulent wake synthesis stages of the filament variants (paper section 4; Table 1's
// "turbulent wake synthesis" column). Two stages, because the second needs the step's dt:
//  "wake synthesis", after the SPH forces: Cv from the obstacles' current positions, separation
//    detection (Eq. 4), an emission event when the clock reaches the next k / f (Fig. 3, Eqs.
//    5-7), and the induced velocity of the alive filaments superposed on the liquid in Cv
//    (Eqs. 9-10) without accumulation;
//  "filament advection", after the time step is chosen: nodes move with the interpolated SPH
//    velocity (plus self-induction if enabled); filaments whose centroid leaves Cv, or with no
//    node in liquid, are removed.
// The filaments and the emission clock live in the state's WakeState component
// (synthesis/wake_state.h), where the output and the checkpoint read them.
#pragma once

#include <memory>
#include <vector>

#include "synthesis/wake_state.h"
#include "synthesis/wake_step.h"

namespace wake {

// Scratch space of the stages and the last step's separation result (for diagnostics/tests).
struct FilamentWakeWork;

WakeStages makeFilamentWakeStages();

// Removes filaments whose node centroid lies outside `region`; returns how many.
std::size_t removeFilamentsOutside(FilamentSet& filaments, const Domain& region);

// WakeParameters::element_budget: removes filaments until the rest hold at most nodes_per_liquid x
// liquid_in_region nodes, in the given order (oldest = lowest index first; longest = most nodes
// first, ties oldest first); nodes_per_liquid = 0 keeps all. Returns how many were removed.
std::size_t enforceElementBudget(FilamentSet& filaments, double nodes_per_liquid,
                                 std::size_t liquid_in_region, WakeParameters::BudgetRemoval order);

}  // namespace wake
