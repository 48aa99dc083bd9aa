// The micropolar model for turbulent SPH liquids (Bender, Koschier, Kugelstadt & Weiler 2017,
// "A micropolar material model for turbulent SPH fluids", SCA, Eqs. 9-10 of its inviscid,
// non-dissipative form; TVCG 2019 extends it with foam). Each liquid particle carries a
// micro-rotation omega (rad/s, the liquid field kMicroRotation below) besides its velocity v:
//   dv/dt     += nu_t curl(omega),                                        (linear)
//   domega/dt  = (nu_t / Theta) (curl(v) - 2 omega) + nu_omega lap(omega) (angular)
// omega relaxes towards half the vorticity at the rate 2 nu_t / Theta and keeps rotation that the
// SPH velocity field has lost to numerical diffusion; the linear term gives it back. At
// omega = curl(v) / 2 the linear term is -nu_t/2 lap(v) for a divergence-free v: a lagged
// negative viscosity, which is where the extra detail comes from.
//
// Discretisation (ours; the paper leaves the SPH operators open):
//  - both curls from the first-order corrected SPH gradient, G_i = A_i L_i^-1 with
//    A_i = sum_j V_j (u_j - u_i) (x) gradW_ij and L_i = sum_j V_j (x_j - x_i) (x) gradW_ij over
//    liquid j: exact for linear fields wherever L_i is invertible (also at the free surface),
//    so a rigidly rotating block with omega = its angular velocity stays exactly in equilibrium
//    (uniform omega has no curl, rigid rotation has curl 2 Omega). Uncorrected, the lattice sum
//    is 1.020 x the curl (tests/turbulence/vorticity_confinement_test.cpp), which would spin such
//    a block up. Where L_i is rejected (fewer than kMinGradientNeighbours liquid neighbours
//    within h, or cond_F(L_i) above kMaxGradientConditionNumber: spray) both curls are zero;
//  - lap(omega) by Brookshaw's form with the pair-symmetric volume 2 m_j / (rho_i + rho_j), so
//    that diffusion conserves sum_i m_i omega_i exactly;
//  - the walls are left out of the sums, as in vorticity confinement (their no-slip shear is one
//    or two particle layers thick);
//  - omega is advanced with the -2 omega term implicit (backward Euler): unconditionally stable
//    whatever nu_t / Theta; the diffusion is explicit and sub-stepped so that each sub-step keeps
//    dt_s nu_omega D_i <= 1/2 (D_i the Laplacian's diagonal: Gershgorin's bound halved).
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/particle_fields.h"
#include "core/pipeline.h"
#include "core/vec3.h"
#include "turbulence/micropolar_parameters.h"

namespace wake {

// omega per liquid particle: written into every frame (`micro_rotation`, rad/s) and checkpointed.
// The variant's pipeline declares it (state.liquid.declare) so that frame 0 already has it.
inline constexpr ParticleField<Vec3> kMicroRotation{
    {"micro_rotation", "rad/s", "micro-rotation omega of the micropolar model (Bender et al. 2017)",
     kPerFrame | kInCheckpoint}};
struct SimulationState;

// Per-particle values of the last evaluation, one entry per liquid particle.
struct MicropolarField {
  std::vector<Vec3> velocity_curl;       // curl(v)_i, 1/s (zero where L_i is rejected)
  std::vector<Vec3> rotation_curl;       // curl(omega)_i, rad/(m s)
  std::vector<Vec3> acceleration;        // nu_t curl(omega)_i, m/s^2
  std::vector<Vec3> rotation_laplacian;  // lap(omega)_i, rad/(m^2 s), then scratch of the update
  std::vector<std::uint8_t> corrected;   // 1 where L_i was accepted
  double max_diagonal = 0.0;             // max_i D_i of the Laplacian, 1/m^2
  int diffusion_substeps = 0;            // of the last micro-rotation update
};

// curl(v), curl(omega) and lap(omega) of every liquid particle, in one pass over the neighbours
// (resizes the field's vectors). Needs this step's liquid neighbour lists and densities.
void computeMicropolarCurls(const SimulationState& state, MicropolarField& field);

// lap(omega)_i of every liquid particle for the given omega (one per liquid particle, rad/s)
// into `out` (resized, rad/(m^2 s)); returns max_i D_i (1/m^2), D_i = 2 sum_j V_ij
// |x_ij . gradW_ij| / (r^2 + 0.01 h^2).
double microRotationLaplacian(const SimulationState& state, std::span<const Vec3> omega,
                              std::vector<Vec3>& out);

// One time step dt (s) of the angular equation from field.velocity_curl, in place on the
// kMicroRotation field, which must be declared (std::logic_error otherwise). Throws
// std::invalid_argument on parameters out of range.
void advanceMicroRotation(SimulationState& state, const MicropolarParameters& params,
                          MicropolarField& field, double dt);

// The two stages (Table 1's turbulent wake synthesis column): "micropolar coupling" (curls, then
// liquid.acceleration += nu_t curl(omega); after the SPH forces, before the time step so that the
// force bound sees it) and "micro-rotation update" (after the time step is chosen, before
// integration: advanceMicroRotation with state.dt). `field` (created when null) keeps the last
// evaluation for diagnostics.
std::pair<Stage, Stage> makeMicropolarStages(const MicropolarParameters& params,
                                             std::shared_ptr<MicropolarField> field = nullptr);

}  // namespace wake
