// The shedding mode of the filament variants (WakeParameters::Emission::kShedding):
// a Karman street instead of the paper's section loops. A bluff body in a current sheds one
// vortex per half period from alternating sides, at f_s = St U / D (Roshko 1954; St = 0.2 for a
// circular cylinder over a wide range of Re), each vortex holding what its separated shear
// layer fed into it during that half period. In a liquid of depth H over a floor the shed
// vortices are vertical lines from the floor to the surface (a shallow wake; the floor and the
// surface are mirrors, vortex/filament_images.h).
//
// Frame: z is up (as everywhere in the SPH); e = v0 / |v0| along the flow; c = z x e across
// it, horizontal. Side +1 is the body's +c side, -1 its -c side. Units: m, m/s, m^2/s.
#pragma once

#include <cstdint>

#include "core/boundary_particles.h"
#include "core/neighbour_lists.h"
#include "synthesis/wake_state.h"
#include "vortex/filament_set.h"
#include "vortex/separation_detection.h"

namespace wake {

// c = unit(z x v0): the horizontal direction across the flow. v0 must not be vertical.
Vec3 crossFlowDirection(const Vec3& flow_velocity);

// D: max - min of c . x over the boundary particles of obstacle `body` (m); 0 without any.
double crossFlowWidth(const BoundaryParticles& boundary, std::uint16_t body,
                      const Vec3& flow_velocity);

// Resolves the shedding mode's derived parameters once the obstacles are sampled: body_width =
// D of obstacle 1; nominal_reynolds = rho0 |v0| D / mu (kg/m^3, Pa s); street = (nominal Re >=
// the onset of shedding); strouhal, where 0, from the cylinder's St(Re) at the nominal Re
// (synthesis/strouhal_relation.h); emission_frequency = 2 St |v0| / D; and region_margin = 1.5 D
// and region_taper = D where they are negative ("derived"). Nothing for the sections mode. Throws
// std::invalid_argument in the shedding mode without an obstacle.
void resolveSheddingParameters(WakeParameters& w, const BoundaryParticles& boundary,
                               double rest_density, double dynamic_viscosity);

// delta_s, m: the core radius of a line shed by a body `width` (D, m) across: shed_core_ratio x
// D, at least 2 core_radius (the support radius h by default). A thinner core is a
// structure the SPH cannot carry: its SPH part grows against it (docs/method_choices.md, "Shedding
// mode", measured with experiments/wake_consistency.py; wake.core_radius 0.125 gives h / 2 there).
double shedCoreRadius(const WakeParameters& w, double width);

// The side an event sheds from: event k (the one at time k / f, k >= 1) sheds from side +1 for
// odd k and -1 for even k, so the sides alternate and a resumed run continues the sequence.
int shedSide(long long event);

// One emission event: nothing where the street is off (nominal Re below the onset); otherwise,
// for each obstacle wetted on `side` (the side of c . x against the mean of its particles), one
// open vertical line is appended to `out`, from the floor (the tank's, or the body's lowest
// particle in an open-bottom tank) to plane beta (the highest liquid within h of the section
// through the body's wetted particle with the largest Re_i on that side; Eq. 4's Re_i, Re0 plays
// no part), with nodes at most node_spacing apart. Node k lies at the body's shoulder at its
// height (its particles' extreme c . x on `side` within half a node spacing in z; where the body
// has none, the nearest height that has), moved delta_s across the flow into the liquid: the
// separated shear layer. delta_s = shedCoreRadius(D_body) is also the line's core.
// Circulation U_e^2 / (2 f) (shed_circulation.h, with f = 2 f_s: half a shedding period), U_e
// the mean liquid speed relative to the body within h of that particle; the vorticity points
// along -side x z (the +c side's shear layer turns clockwise seen from above). The closing
// segment (last node -> first) is switched off: the line ends at the floor and the surface,
// where its images continue it. Returns lines added.
std::size_t emitShedFilaments(const SimulationState& state, const SeparationResult& separation,
                              int side, FilamentSet& out, NeighbourLists& scratch);

}  // namespace wake
