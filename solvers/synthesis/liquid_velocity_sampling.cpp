#include "synthesis/liquid_velocity_sampling.h"

#include <stdexcept>

namespace wake {

void sampleLiquidVelocity(std::span<const Vec3> points, const LiquidParticles& liquid,
                          const NeighbourSearch& liquid_grid, const SmoothingKernel& kernel,
                          double dt, std::span<Vec3> velocities, std::span<std::uint8_t> wet,
                          NeighbourLists& scratch, std::span<const Vec3> subtract) {
  if (velocities.size() != points.size() || wet.size() != points.size())
    throw std::invalid_argument("sampleLiquidVelocity: one velocity and flag per point");
  if (!subtract.empty() && subtract.size() != liquid.size())
    throw std::invalid_argument("sampleLiquidVelocity: subtract needs one entry per particle");
  liquid_grid.query(points, scratch);
  const auto m = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(static) if (m > 4096)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    double weight = 0.0;
    Vec3 sum{};
    for (const std::uint32_t j : scratch.of(static_cast<std::size_t>(k))) {
      const double w =
          liquid.mass[j] / liquid.density[j] * kernel.value(norm(points[k] - liquid.position[j]));
      weight += w;
      const Vec3 v = subtract.empty() ? liquid.velocity[j] : liquid.velocity[j] - subtract[j];
      sum += (v + liquid.acceleration[j] * dt) * w;
    }
    wet[k] = weight > 0.0 ? 1 : 0;
    velocities[k] = weight > 0.0 ? sum / weight : Vec3{};
  }
}

}  // namespace wake
