#include "vortex/separation_detection.h"

#include <stdexcept>

#include "core/simulation_state.h"

namespace wake {

void detectSeparation(const SimulationState& state, double critical_reynolds,
                      SeparationResult& out) {
  const BoundaryParticles& b = state.boundary;
  const FluidParticles& f = state.fluid;
  if (state.fluid_grid.pointCount() != f.size())
    throw std::logic_error("detectSeparation: the liquid grid is not built over this liquid");
  const std::size_t nb = b.size();
  out.reynolds.assign(nb, 0.0);
  out.mean_density.assign(nb, 0.0);
  out.mean_relative_velocity.assign(nb, {});
  out.liquid_count.assign(nb, 0);
  out.points.clear();

  std::vector<std::uint32_t> obstacle;
  std::vector<Vec3> queries;
  for (std::size_t k = 0; k < nb; ++k)
    if (b.body[k] != 0) {
      obstacle.push_back(static_cast<std::uint32_t>(k));
      queries.push_back(b.position[k]);
    }
  state.fluid_grid.query(queries, out.neighbours);

  const double mu = state.sph.dynamic_viscosity;
  for (std::size_t q = 0; q < obstacle.size(); ++q) {
    const std::uint32_t k = obstacle[q];
    double rho = 0.0;
    Vec3 v{};
    const auto near = out.neighbours.of(q);
    for (std::uint32_t j : near) {
      rho += f.density[j];
      v += f.velocity[j];
    }
    if (near.empty()) continue;
    const double count = static_cast<double>(near.size());
    out.liquid_count[k] = static_cast<std::uint32_t>(near.size());
    out.mean_density[k] = rho / count;
    out.mean_relative_velocity[k] = v / count - b.velocity[k];
    // Eq. 4: Re_i = rho_bar |v_bar| L_i / mu.
    out.reynolds[k] =
        out.mean_density[k] * norm(out.mean_relative_velocity[k]) * b.characteristic_length[k] / mu;
    if (out.reynolds[k] > critical_reynolds) out.points.push_back(k);
  }
}

}  // namespace wake
