#include "core/fault_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/simulation_state.h"

namespace wake {
namespace {

// Why particle i is faulty, or nullptr when it is fine.
const char* faultOf(const LiquidParticles& f, std::size_t i, const Domain& domain,
                    double max_density, double max_speed2) {
  if (!isFinite(f.position[i]) || !isFinite(f.velocity[i]))
    return "non-finite position or velocity";
  if (!std::isfinite(f.density[i]) || !std::isfinite(f.pressure[i]))
    return "non-finite density or pressure";
  if (f.density[i] > max_density) return "density blow-up";
  if (squaredNorm(f.velocity[i]) > max_speed2) return "speed blow-up";
  if (!domain.contains(f.position[i])) return "left the domain";
  return nullptr;
}

}  // namespace

void checkForFaults(const SimulationState& state, const FaultLimits& limits) {
  const LiquidParticles& f = state.liquid;
  const double max_density = limits.max_density_ratio * state.sph.rest_density;
  const double max_speed = limits.max_speed > 0.0 ? limits.max_speed : state.sph.speed_of_sound;
  const double max_speed2 = max_speed * max_speed;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  std::ptrdiff_t first = std::numeric_limits<std::ptrdiff_t>::max();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (faultOf(f, i, state.domain, max_density, max_speed2)) first = std::min(first, i);
  if (first == std::numeric_limits<std::ptrdiff_t>::max()) return;

  const auto i = static_cast<std::size_t>(first);
  const Vec3 x = f.position[i], v = f.velocity[i];
  std::ostringstream msg;
  msg.precision(6);
  msg << "step " << state.step << " (t = " << state.time << " s): particle id " << f.id[i] << ": "
      << faultOf(f, i, state.domain, max_density, max_speed2) << "; position (" << x.x << ", "
      << x.y << ", " << x.z << ") m, velocity (" << v.x << ", " << v.y << ", " << v.z
      << ") m/s, density " << f.density[i] << " kg/m^3, pressure " << f.pressure[i]
      << " Pa (limits: density <= " << max_density << ", speed <= " << max_speed << ")";
  throw SimulationFault(msg.str(), state.step, f.id[i]);
}

}  // namespace wake
