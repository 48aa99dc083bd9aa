// The vortex particle baseline (Shao et al. 2013, "Synthesizing solid-induced turbulence for
// particle-based fluids"; RECONSTRUCTED, its formulas were not available;
// docs/method.md#vortex-particle-method).
// It shares with the filament variants the separation criterion (Eq. 4 with Re0), the emission
// clock (events at k / f), the wake region Cv and the non-accumulating superposition (Eq. 9);
// only what induces u' differs. Assumed, per step:
//  "vortex particle synthesis", after the SPH forces: take out last step's u', Cv, separation
//    detection; at an event, the liquid particle nearest to each separation point is shed as a
//    vortex particle at its position with its volume V_p = m/rho and a vorticity comparable to
//    Eq. 6 (a liquid particle nearest to several separation points is shed once and carries the
//    sum of their vorticities):
//      physical mode: omega_p V_p = Gamma_s l_s e_s, Gamma_s = U_e^2 / (2 f) the filament's shed
//        circulation, e_s = (n_s x v_bar_s)/|...|, l_s = (2 d0)^2 / (w n_slabs): the point's
//        share (2 d0)^2 of the surface over the slab width w is the length of separating shear
//        layer it stands for, and 1/n_slabs is the share the filaments of one event split Gamma
//        by (the obstacle's separation points span n_slabs alpha-slabs). Summed over an event:
//        Gamma / n_slabs times the length of the separation band in each slab, where a filament
//        carries it around the whole section. (l_s = w / n_slabs, one slab width per point,
//        counted every point of the 2-D band as a separate line and blew the paper-size bunny up
//        at 1.3 s with 63 m/s induced);
//      paper mode: omega_p = paper_scale * omega_s of Eq. 6;
//    then u'_k = 1/(4 pi) sum_p V_p omega_p x (x_k - x_p) / (|x_k - x_p|^2 + delta^2)^(3/2) on
//    the liquid in Cv;
//  "vortex particle advection", after the time step: x_p moves with the interpolated SPH
//    velocity and is kept out of solids (solid_constraint.h); omega_p stretches by the SPH
//    velocity gradient (d omega/dt = (omega . nabla) u, exp(G dt) omega), its growth capped at
//    the strain the liquid resolves, 4 |v0| / h (a gradient from a few neighbours blew the paper
//    bunny up in three steps without it), and decays with half-life wake.vortex_half_life (the
//    artificial dissipation); particles leaving Cv or the liquid are removed, then the oldest
//    beyond wake.element_budget.
// The vortex particles live in the state's WakeState component (synthesis/wake_state.h), where the
// output and the checkpoint read them.
#pragma once

#include <memory>

#include "synthesis/wake_state.h"
#include "synthesis/wake_step.h"

namespace wake {

WakeStages makeVortexParticleStages();

// WakeParameters::element_budget for vortex particles (the filaments' overload is in
// synthesis/filament_wake_stages.h): removes the oldest (lowest indices: they
// are appended in emission order and removals keep it) until at most per_liquid x
// liquid_in_region remain; per_liquid = 0 keeps all. Returns how many were removed.
std::size_t enforceElementBudget(VortexParticles& particles, double per_liquid,
                                 std::size_t liquid_in_region);

// One emission event (exposed for tests): appends the shed vortex particles to
// state.vortex_particles and returns how many. Needs this step's liquid grid and `separation`.
std::size_t shedVortexParticles(SimulationState& state, const SeparationResult& separation,
                                NeighbourLists& scratch);

}  // namespace wake
