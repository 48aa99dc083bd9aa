#include "turbulence/vorticity_confinement.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "core/simulation_state.h"

namespace wake {

namespace {

// omega_i of every liquid particle; with `weights`, also each listed pair's
// g_ij = W'(r)/r V_j at its list position.
void vorticitySums(const SimulationState& state, std::vector<Vec3>& vorticity,
                   std::vector<double>* weights) {
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
  const NeighbourLists& lists = state.liquid_neighbours;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  vorticity.resize(f.size());
  if (weights) weights->resize(lists.totalPairs());
  // V_j = m_j / rho_j once per particle, not once per pair.
  std::vector<double> volume(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) volume[i] = f.mass[i] / f.density[i];
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], vi = f.velocity[i];
    const std::span<const std::uint32_t> near = lists.of(i);
    double* g = weights ? weights->data() + lists.offsets[i] : nullptr;
    Vec3 w{};
    for (std::size_t k = 0; k < near.size(); ++k) {
      const std::uint32_t j = near[k];
      const Vec3 xij = xi - f.position[j];
      const double gij = W.derivativeOverR(norm(xij)) * volume[j];
      if (g) g[k] = gij;
      w += cross(xij * gij, f.velocity[j] - vi);
    }
    vorticity[i] = w;
  }
}

// The confinement from field.vorticity; with `weights` (from vorticitySums on the same lists)
// the pairs' kernel factors are read instead of evaluated: the same numbers either way (V_j
// computed as m_j / rho_j in both).
void confinementSums(const SimulationState& state, double epsilon, VorticityConfinementField& field,
                     const std::vector<double>* weights) {
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw std::invalid_argument("computeConfinement: epsilon must be finite and >= 0");
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
  const NeighbourLists& lists = state.liquid_neighbours;
  const double h = W.supportRadius();
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  if (field.vorticity.size() != f.size())
    throw std::invalid_argument("computeConfinement: one vorticity per liquid particle needed");
  std::vector<double> magnitude(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) magnitude[i] = norm(field.vorticity[i]);
  field.acceleration.assign(f.size(), Vec3{});
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double wi = magnitude[i];
    if (!(wi > 0.0)) continue;
    const Vec3 xi = f.position[i];
    const std::span<const std::uint32_t> near = lists.of(i);
    const double* g = weights ? weights->data() + lists.offsets[i] : nullptr;
    Vec3 eta{};
    for (std::size_t k = 0; k < near.size(); ++k) {
      const std::uint32_t j = near[k];
      const Vec3 xij = xi - f.position[j];
      const double gij = g ? g[k] : W.derivativeOverR(norm(xij)) * (f.mass[j] / f.density[j]);
      eta += xij * (gij * (magnitude[j] - wi));
    }
    const double gn = norm(eta);
    if (!(gn * h > 1e-9 * wi)) continue;
    field.acceleration[i] = cross(eta / gn, field.vorticity[i]) * (epsilon * h * wi);
  }
}

}  // namespace

void computeVorticity(const SimulationState& state, std::vector<Vec3>& vorticity) {
  vorticitySums(state, vorticity, nullptr);
}

void computeConfinement(const SimulationState& state, double epsilon,
                        VorticityConfinementField& field) {
  confinementSums(state, epsilon, field, nullptr);
}

Stage makeVorticityConfinementStage(const VorticityConfinementParameters& params,
                                    std::shared_ptr<VorticityConfinementField> field) {
  if (!field) field = std::make_shared<VorticityConfinementField>();
  return {"vorticity confinement", TimingColumn::kTurbulentWakeSynthesis,
          [params, field](SimulationState& state) {
            vorticitySums(state, field->vorticity, &field->pair_weight);
            confinementSums(state, params.epsilon, *field, &field->pair_weight);
            LiquidParticles& f = state.liquid;
            const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
            for (std::ptrdiff_t i = 0; i < n; ++i) f.acceleration[i] += field->acceleration[i];
          }};
}

}  // namespace wake
