#include "surface/normalised_divergence.h"

#include <cmath>
#include <span>

#include "core/simulation_state.h"

namespace wake {

namespace {

// d' sum_j (f_i - f_j).gradW_ij V_j / sum_j e_ij.gradW_ij V_j over the included neighbours, with
// e_ij = x_ij (d' = 3) or, for the tangential form, x_ij without its component along f_i (d' = 2).
template <bool kTangential>
void divergenceRatio(const SimulationState& state, std::span<const Vec3> field,
                     std::span<const std::uint8_t> include, std::span<const double> volume,
                     std::span<double> out) {
  const LiquidParticles& f = state.liquid;
  const SmoothingKernel& W = state.kernel;
  const bool all = include.empty();
  const double dims = kTangential ? 2.0 : 3.0;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  const Vec3* position = f.position.data();
  const double* v = volume.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // Only included particles get a divergence: the surface tension stage needs it on the
    // surface set alone, a sixth of the liquid, and the pass over every particle's neighbours
    // was most of the stage's cost.
    if (!all && !include[i]) {
      out[i] = 0.0;
      continue;
    }
    const double xi = f.position[i].x, yi = f.position[i].y, zi = f.position[i].z;
    const double fx = field[i].x, fy = field[i].y, fz = field[i].z;
    const std::span<const std::uint32_t> near = state.liquid_neighbours.of(i);
    const std::uint32_t* idx = near.data();
    const std::size_t count = near.size();
    double num = 0.0, den = 0.0;
    // Vectorised over neighbours (gathers, the excluded ones masked by a zero weight); the
    // lanes' sums are combined the same way for every particle and thread count.
#pragma omp simd reduction(+ : num, den)
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t j = idx[k];
      const double in = all || include[j] ? 1.0 : 0.0;
      const double dx = xi - position[j].x, dy = yi - position[j].y, dz = zi - position[j].z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double g = in * W.derivativeOverR(r) * v[j];
      const double gwx = dx * g, gwy = dy * g, gwz = dz * g;
      num += (fx - field[j].x) * gwx + (fy - field[j].y) * gwy + (fz - field[j].z) * gwz;
      if constexpr (kTangential) {
        const double along = dx * fx + dy * fy + dz * fz;
        den += (dx - fx * along) * gwx + (dy - fy * along) * gwy + (dz - fz * along) * gwz;
      } else {
        den += dx * gwx + dy * gwy + dz * gwz;
      }
    }
    out[i] = den != 0.0 ? dims * num / den : 0.0;
  }
}

}  // namespace

void normalisedDivergence(const SimulationState& state, std::span<const Vec3> field,
                          std::span<const std::uint8_t> include, std::span<const double> volume,
                          std::span<double> out) {
  divergenceRatio<false>(state, field, include, volume, out);
}

void tangentialDivergence(const SimulationState& state, std::span<const Vec3> normals,
                          std::span<const std::uint8_t> include, std::span<const double> volume,
                          std::span<double> out) {
  divergenceRatio<true>(state, normals, include, volume, out);
}

}  // namespace wake
