#include "surface/csf_surface_tension.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "core/simulation_state.h"
#include "surface/normalised_divergence.h"

namespace wake {
namespace {

// grad c_i = sum_j V_j gradW_ij (Eq. 12) of the colour c_i = sum_j V_j W_ij (Eq. 11),
// V_j = m_j / rho_j. c itself is not needed (the surface set, the normals and the force use only
// its gradient), so the pass evaluates only dW/dr.
void computeColour(const SimulationState& state, SurfaceTensionField& field) {
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  // V_j once per particle rather than once per pair: a division less in the pair loop.
  std::vector<double>& volume = field.volume;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t j = 0; j < n; ++j) volume[j] = f.mass[j] / f.density[j];
  const Vec3* position = f.position.data();
  const double* v = volume.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double xi = position[i].x, yi = position[i].y, zi = position[i].z;
    const std::span<const std::uint32_t> near = state.liquid_neighbours.of(i);
    const std::uint32_t* idx = near.data();
    const std::size_t count = near.size();
    double gx = 0.0, gy = 0.0, gz = 0.0;
    // Vectorised over neighbours (gathers): the loop is the stage's main cost, a sqrt and a
    // division per pair. The sums are reassociated across lanes, the same way for every
    // particle and thread count, so the result stays deterministic.
#pragma omp simd reduction(+ : gx, gy, gz)
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t j = idx[k];
      const double dx = xi - position[j].x, dy = yi - position[j].y, dz = zi - position[j].z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double g = v[j] * W.derivativeOverR(r);
      gx += dx * g;
      gy += dy * g;
      gz += dz * g;
    }
    field.colour_gradient[i] = {gx, gy, gz};
  }
}

}  // namespace

void computeSurfaceGeometry(const SimulationState& state, const SurfaceTensionParameters& params,
                            SurfaceTensionField& field) {
  const std::size_t n = state.liquid.size();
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
    tangentialDivergence(state, field.normal, field.on_surface, field.volume, field.curvature);
  else
    normalisedDivergence(state, field.normal, field.on_surface, field.volume, field.curvature);
  const double kappa_max = params.maxCurvatureFor(h);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i)
    field.curvature[i] =
        field.on_surface[i] ? std::clamp(-field.curvature[i], -kappa_max, kappa_max) : 0.0;
}

void applySurfaceTension(SimulationState& state, double sigma, double delta_scale,
                         const SurfaceTensionField& field) {
  LiquidParticles& f = state.liquid;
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
  return {
      "surface tension", TimingColumn::kSurfaceTension, [params, field](SimulationState& state) {
        computeSurfaceGeometry(state, params, *field);
        applySurfaceTension(state, params.sigma, params.delta_scale, *field);
        state.components.get<SurfaceTensionDiagnostics>().surface_particles = field->surfaceCount();
      }};
}

StepCounter surfaceParticlesCounter() {
  return {{"surface_particles", "1", "liquid in the surface set B this step"},
          [](const SimulationState& s) {
            const auto* d = s.components.find<SurfaceTensionDiagnostics>();
            return d ? static_cast<double>(d->surface_particles) : 0.0;
          }};
}

}  // namespace wake
