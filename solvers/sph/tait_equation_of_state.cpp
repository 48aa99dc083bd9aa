#include "sph/tait_equation_of_state.h"

#include <algorithm>
#include <cmath>

#include "core/simulation_state.h"

namespace wake {

double taitStiffness(const SphParameters& params) {
  return params.rest_density * params.speed_of_sound * params.speed_of_sound / params.tait_exponent;
}

double taitPressure(double density, const SphParameters& params) {
  const double stiffness = taitStiffness(params);
  const double ratio = density / params.rest_density;
  // gamma = 7 is the common case: repeated squaring is exact and much cheaper than std::pow.
  const double powered = params.tait_exponent == 7.0
                             ? ratio * ratio * ratio * ratio * ratio * ratio * ratio
                             : std::pow(ratio, params.tait_exponent);
  const double p = stiffness * (powered - 1.0);
  return params.clamp_negative_pressure ? std::max(p, 0.0) : p;
}

void computeTaitPressure(SimulationState& state) {
  LiquidParticles& f = state.liquid;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) f.pressure[i] = taitPressure(f.density[i], state.sph);
}

}  // namespace wake
