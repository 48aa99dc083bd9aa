#include "sph/pressure_viscosity_forces.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/simulation_state.h"

namespace wake {
namespace {

// min(v.x, 0): Monaghan's Pi_ij acts only on approaching pairs. Selected rather than branched on,
// since the sign of v.x varies from pair to pair.
inline double approachingRate(const Vec3& vij, const Vec3& xij) {
  const double vx = dot(vij, xij);
  return vx < 0.0 ? vx : 0.0;
}

}  // namespace

void computePressureViscosityForces(SimulationState& state) {
  FluidParticles& f = state.fluid;
  const BoundaryParticles& b = state.boundary;
  const SmoothingKernel& W = state.kernel;
  const SphParameters& prm = state.sph;
  const double h = W.supportRadius();
  const double eps_h2 = 0.01 * h * h;
  const double visc_fluid = 2.0 * prm.viscosity_alpha * h * prm.speed_of_sound;
  const double visc_boundary = 0.5 * prm.boundary_viscosity_alpha * h * prm.speed_of_sound;
  const double inv_rho0_sq = 1.0 / (prm.rest_density * prm.rest_density);
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  // p / rho^2 once per particle instead of once per pair: the same value, a division less.
  std::vector<double> pressure_term(f.size());
  // p_ref of fluid.pressure_reference "hydrostatic" (core/sph_parameters.h), 0 otherwise.
  const bool referenced = prm.pressure_reference == PressureReference::kHydrostatic;
  const double ref_weight = -prm.rest_density * prm.gravity.z;  // rho0 |g|, Pa/m
  const auto reference = [&](const Vec3& x) {
    return referenced ? ref_weight * std::max(prm.still_surface_z - x.z, 0.0) : 0.0;
  };
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    pressure_term[i] = (f.pressure[i] - reference(f.position[i])) / (f.density[i] * f.density[i]);
  // The boundary's own pressure term P_b of a_i -= sum_b Psi_b (p_i/rho_i^2 + P_b) gradW_ib
  // (core/sph_parameters.h, BoundaryPressure): per boundary particle for kGhost, p_i / rho0^2 of
  // the liquid particle for kMirrored, nothing for kAkinci.
  // States built by hand without the "boundary pressure" stage have no ghost pressure.
  // With the reference the ghost's p_b - p_ref is clamped at 0, as p_b itself is: a ghost with
  // few liquid neighbours has a small rho_b and p_b = 0, and -p_ref / rho_b^2 is unbounded as
  // rho_b -> 0 (bunny_quick's mesh: a particle at 250 m/s after the first step). Bounding it as
  // -p_ref / max(rho_b, rho0)^2 instead slowed cylinder_static_quick's channel upstream of the
  // body to 0.89 v0 (ObstacleScenes.ChannelReachesSteadyStateAroundTheCylinder; 0.9-1.1 asserted).
  const bool ghost =
      prm.boundary_pressure == BoundaryPressure::kGhost && b.pressure.size() == b.size();
  const double mirror = prm.boundary_pressure == BoundaryPressure::kMirrored ? inv_rho0_sq : 0.0;
  std::vector<double> boundary_term(ghost ? b.size() : 0);
  const auto nb = static_cast<std::ptrdiff_t>(boundary_term.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < nb; ++k)
    boundary_term[k] = b.density[k] > 0.0
                           ? std::max(b.pressure[k] - reference(b.position[k]), 0.0) /
                                 (b.density[k] * b.density[k])
                           : 0.0;
  // The viscosity acts on the SPH part of the velocity, v - u' (issue 17, item 1): u' is the wake
  // synthesis' model of flow below the resolution (Eq. 9), re-imposed every step; damping it
  // with the resolved flow's viscosity would leave -(damping of u') in v for good, a field that
  // grows against u'. Without a wake stage u' is 0 and the velocity is read as it is;
  // fluid.viscosity_on_induced restores the whole velocity.
  bool any_induced = false;
  for (std::size_t i = 0;
       !prm.viscosity_on_induced && i < f.induced_velocity.size() && !any_induced; ++i)
    any_induced = f.induced_velocity[i].x != 0.0 || f.induced_velocity[i].y != 0.0 ||
                  f.induced_velocity[i].z != 0.0;
  std::vector<Vec3> sph_velocity;
  if (any_induced) {
    sph_velocity.resize(f.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) sph_velocity[i] = f.velocity[i] - f.induced_velocity[i];
  }
  const Vec3* velocity = any_induced ? sph_velocity.data() : f.velocity.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], vi = velocity[i];
    const double rho_i = f.density[i];
    const double pi_term = pressure_term[i];
    // Gravity, and with the hydrostatic reference its pressure's exact gradient below the still
    // surface, -grad p_ref / rho_i = -(rho0 / rho_i) g: the two nearly cancel in still water.
    Vec3 a = prm.gravity;
    if (referenced && xi.z < prm.still_surface_z) a -= prm.gravity * (prm.rest_density / rho_i);
    // Each pair term is brought onto one denominator, den_W (rho_i + rho_j)(r^2 + 0.01 h^2), so a
    // pair costs one division instead of three; this reassociates the sums at round-off level.
    for (std::uint32_t j : state.fluid_neighbours.of(i)) {
      const Vec3 xij = xi - f.position[j];
      const double r2 = squaredNorm(xij);
      const SmoothingKernel::Fraction dW = W.derivativeOverRFraction(std::sqrt(r2));
      const double b_ij = (rho_i + f.density[j]) * (r2 + eps_h2);
      const double pressure = pi_term + pressure_term[j];
      const double viscosity = -visc_fluid * approachingRate(vi - velocity[j], xij);
      a -= xij * (dW.num * f.mass[j] * (pressure * b_ij + viscosity) / (dW.den * b_ij));
    }
    const double visc_b = visc_boundary / rho_i;
    const double own = pi_term + (f.pressure[i] - reference(xi)) * mirror;
    for (std::uint32_t k : state.boundary_neighbours.of(i)) {
      const Vec3 xib = xi - b.position[k];
      const double r2 = squaredNorm(xib);
      const SmoothingKernel::Fraction dW = W.derivativeOverRFraction(std::sqrt(r2));
      const double soft_r2 = r2 + eps_h2;
      const double friction = -visc_b * approachingRate(vi - b.velocity[k], xib);
      const double pressure = ghost ? own + boundary_term[k] : own;
      a -= xib * (dW.num * b.psi[k] * (pressure * soft_r2 + friction) / (dW.den * soft_r2));
    }
    f.acceleration[i] = a;
  }
}

}  // namespace wake
