#include "surface/csf_surface_tension.h"

#include <algorithm>
#include <vector>

#include "core/simulation_state.h"
#include "surface/normalised_divergence.h"

namespace wake {
namespace {

// c_i = sum_j V_j W_ij (Eq. 11) and grad c_i = sum_j V_j gradW_ij (Eq. 12), V_j = m_j / rho_j.
void computeColour(const SimulationState& state, SurfaceTensionField& field) {
  const FluidParticles& f = state.fluid;
  const CubicSplineKernel& W = state.kernel;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  // V_j once per particle rather than once per pair: a division less in the pair loop.
  std::vector<double>& volume = field.volume;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t j = 0; j < n; ++j) volume[j] = f.mass[j] / f.density[j];
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i];
    double c = 0.0;
    Vec3 grad{};
    for (std::uint32_t j : state.fluid_neighbours.of(i)) {
      const Vec3 xij = xi - f.position[j];
      const double r = norm(xij);
      const double v = volume[j];
      c += v * W.value(r);
      grad += xij * (v * W.derivativeOverR(r));
    }
    field.colour[i] = c;
    field.colour_gradient[i] = grad;
  }
}

}  // namespace

void computeSurfaceGeometry(const SimulationState& state, const SurfaceTensionParameters& params,
                            SurfaceTensionField& field) {
  const std::size_t n = state.fluid.size();
  field.resize(n);
  computeColour(state, field);
  const double h = state.kernel.supportRadius();
  const double l0 = params.thresholdFor(h);
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double g = norm(field.colour_gradient[i]);
    field.on_surface[i] = g > l0 ? 1 : 0;
    field.normal[i] = field.on_surface[i] ? field.colour_gradient[i] / g : Vec3{};
  }
  // kappa = -div n (Eq. 13) over neighbours in B.
  if (params.curvature == SurfaceTensionParameters::Curvature::kTangential)
    tangentialDivergence(state, field.normal, field.on_surface, field.curvature);
  else
    normalisedDivergence(state, field.normal, field.on_surface, field.curvature);
  const double kappa_max = params.maxCurvatureFor(h);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i)
    field.curvature[i] =
        field.on_surface[i] ? std::clamp(-field.curvature[i], -kappa_max, kappa_max) : 0.0;
}

void applySurfaceTension(SimulationState& state, double sigma, double delta_scale,
                         const SurfaceTensionField& field) {
  FluidParticles& f = state.fluid;
  const double scale = sigma * delta_scale;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (field.on_surface[i])
      f.acceleration[i] += field.colour_gradient[i] * (scale * field.curvature[i] / f.density[i]);
}

Stage makeSurfaceTensionStage(const SurfaceTensionParameters& params,
                              std::shared_ptr<SurfaceTensionField> field) {
  if (!field) field = std::make_shared<SurfaceTensionField>();
  return {"surface tension", TimingColumn::kSurfaceTension,
          [params, field](SimulationState& state) {
            computeSurfaceGeometry(state, params, *field);
            applySurfaceTension(state, params.sigma, params.delta_scale, *field);
            state.wake_diagnostics.surface_particles = field->surfaceCount();
          }};
}

}  // namespace wake
