#include "turbulence/vorticity_confinement.h"

#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>

#include "core/simulation_state.h"

namespace wake {

void computeVorticity(const SimulationState& state, std::vector<Vec3>& vorticity) {
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  vorticity.resize(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], vi = f.velocity[i];
    Vec3 w{};
    for (const std::uint32_t j : state.liquid_neighbours.of(i)) {
      const Vec3 xij = xi - f.position[j];
      const Vec3 grad = xij * (W.derivativeOverR(norm(xij)) * f.mass[j] / f.density[j]);
      w += cross(grad, f.velocity[j] - vi);
    }
    vorticity[i] = w;
  }
}

void computeConfinement(const SimulationState& state, double epsilon,
                        VorticityConfinementField& field) {
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw std::invalid_argument("computeConfinement: epsilon must be finite and >= 0");
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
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
    Vec3 eta{};
    for (const std::uint32_t j : state.liquid_neighbours.of(i)) {
      const Vec3 xij = xi - f.position[j];
      eta += xij * (W.derivativeOverR(norm(xij)) * f.mass[j] / f.density[j] * (magnitude[j] - wi));
    }
    const double g = norm(eta);
    if (!(g * h > 1e-9 * wi)) continue;
    field.acceleration[i] = cross(eta / g, field.vorticity[i]) * (epsilon * h * wi);
  }
}

Stage makeVorticityConfinementStage(const VorticityConfinementParameters& params,
                                    std::shared_ptr<VorticityConfinementField> field) {
  if (!field) field = std::make_shared<VorticityConfinementField>();
  return {"vorticity confinement", TimingColumn::kTurbulentWakeSynthesis,
          [params, field](SimulationState& state) {
            computeVorticity(state, field->vorticity);
            computeConfinement(state, params.epsilon, *field);
            LiquidParticles& f = state.liquid;
            const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
            for (std::ptrdiff_t i = 0; i < n; ++i) f.acceleration[i] += field->acceleration[i];
          }};
}

}  // namespace wake
