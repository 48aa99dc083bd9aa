// Vorticity confinement for SPH liquids: the oldest turbulence-detail baseline (Fedkiw, Stam &
// Jensen 2001, "Visual simulation of smoke", Eq. 11; in SPH as in Macklin & Mueller 2013,
// "Position based fluids", Eqs. 15-16). It puts back the rotation that the discretisation damps
// by pushing the flow around each vortex towards its core:
//   omega_i = sum_j V_j gradW_ij x (v_j - v_i)      over liquid j,
//   eta_i   = sum_j V_j (|omega_j| - |omega_i|) gradW_ij      over liquid j,
//   N_i     = eta_i / |eta_i|,
//   a_i    += epsilon h |omega_i| (N_i x omega_i)   (VorticityConfinementParameters says why).
// N points up the gradient of |omega|, so N x omega turns with the vortex: work is added where
// |omega| varies and nothing where it is uniform (solid-body rotation, a uniform shear).
// The walls are left out of omega: their no-slip shear is resolved by one or two particle
// layers, and confining it pushed a sheet of liquid along every wall (in the quick channel at
// epsilon 0.5, a = epsilon h omega^2 of about 5 m/s^2 along the whole floor; the run left the
// domain at t = 1.0 s). Beside a wall the sums are one-sided, as at the free surface.
// A particle whose eta is a round-off residue (|eta_i| h <= 1e-9 |omega_i|) has no direction and
// gets no force: on a lattice in uniform rotation eta is exactly zero up to round-off, and
// normalising it would give the full force in a random direction.
#pragma once

#include <memory>
#include <vector>

#include "core/pipeline.h"
#include "core/vec3.h"
#include "turbulence/vorticity_confinement_parameters.h"

namespace wake {
struct SimulationState;

// Per-particle fields of the last evaluation, one entry per liquid particle.
struct VorticityConfinementField {
  std::vector<Vec3> vorticity;     // omega_i, 1/s
  std::vector<Vec3> acceleration;  // the confinement's own a_i, m/s^2
  // The stage's scratch: V_j W'(r_ij) / r_ij (1/m) of every listed pair, at the pair's position
  // in the liquid neighbour lists, from the omega pass, so that the eta pass evaluates no kernel
  // (8 B per pair; what it saves: docs/performance.md "Stage shares").
  std::vector<double> pair_weight;
};

// omega_i of every liquid particle into `vorticity` (resized). Needs this step's liquid
// neighbour lists and densities.
void computeVorticity(const SimulationState& state, std::vector<Vec3>& vorticity);

// The confinement acceleration of every liquid particle from `field.vorticity` into
// `field.acceleration` (resized), epsilon dimensionless (>= 0).
void computeConfinement(const SimulationState& state, double epsilon,
                        VorticityConfinementField& field);

// The pipeline stage (Table 1's turbulent wake synthesis column): computeVorticity,
// computeConfinement, then liquid.acceleration += field.acceleration. After the SPH forces and
// before integration. `field` (created when null) keeps the last evaluation for diagnostics.
Stage makeVorticityConfinementStage(const VorticityConfinementParameters& params,
                                    std::shared_ptr<VorticityConfinementField> field = nullptr);

}  // namespace wake
