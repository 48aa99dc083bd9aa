#include "sph/boundary_pressure.h"

#include <algorithm>
#include <cmath>

#include "core/simulation_state.h"
#include "sph/tait_equation_of_state.h"

namespace wake {

void computeBoundaryFillScales(SimulationState& state,
                               const std::function<bool(const Vec3&)>& in_liquid,
                               const Vec3& origin, std::span<const Vec3> wall_shifts,
                               std::span<const Vec3> obstacle_shifts) {
  BoundaryParticles& b = state.boundary;
  const SmoothingKernel& W = state.kernel;
  const double s = state.sph.spacing, h = W.supportRadius();
  const double rho0 = state.sph.rest_density, mass = rho0 * s * s * s;
  b.fill_scale.assign(b.size(), 0.0);
  const auto n = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const Vec3 xb = b.position[k];
    const std::span<const Vec3> shifts = b.body[k] == 0 ? wall_shifts : obstacle_shifts;
    double fill = 0.0;
    for (const Vec3& shift : shifts) {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        const double base = origin[a] + shift[a] + 0.5 * s;
        lo[a] = static_cast<int>(std::floor((xb[a] - h - base) / s));
        hi[a] = static_cast<int>(std::ceil((xb[a] + h - base) / s));
      }
      for (int i = lo[0]; i <= hi[0]; ++i)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int l = lo[2]; l <= hi[2]; ++l) {
            const Vec3 q{origin.x + shift.x + (i + 0.5) * s, origin.y + shift.y + (j + 0.5) * s,
                         origin.z + shift.z + (l + 0.5) * s};
            const double r = norm(q - xb);
            if (r < h && in_liquid(q)) fill += mass * W.value(r);
          }
    }
    fill /= static_cast<double>(std::max<std::size_t>(1, shifts.size()));
    b.fill_scale[k] = fill >= kMinimumFill * rho0 ? rho0 / fill : 0.0;
  }
}

void computeBoundaryPressure(SimulationState& state) {
  const LiquidParticles& f = state.liquid;
  BoundaryParticles& b = state.boundary;
  const NeighbourLists& lists = state.boundary_neighbours;
  const SmoothingKernel& W = state.kernel;
  b.fill_scale.resize(b.size(), 0.0);  // states built by hand: no ghost pressure
  b.density.assign(b.size(), 0.0);
  b.pressure.assign(b.size(), 0.0);
  // Scattered in liquid order by one thread: each boundary particle's sum then has a fixed
  // order, so results do not depend on the thread count; the pairs are few (liquid near walls).
  const std::size_t n = std::min(f.size(), lists.queryCount());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i];
    const double mi = f.mass[i];
    for (const std::uint32_t k : lists.of(i))
      b.density[k] += mi * W.value(norm(xi - b.position[k]));
  }
  SphParameters clamped = state.sph;
  clamped.clamp_negative_pressure = true;  // a wall never pulls the liquid by its own pressure
  const auto nb = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < nb; ++k) {
    b.density[k] *= b.fill_scale[k];
    b.pressure[k] = b.density[k] > 0.0 ? taitPressure(b.density[k], clamped) : 0.0;
  }
}

}  // namespace wake
