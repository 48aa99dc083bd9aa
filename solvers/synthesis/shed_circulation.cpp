#include "synthesis/shed_circulation.h"

#include <numbers>
#include <stdexcept>

namespace wake {

ShedVortex paperShedVortex(double reynolds, const Vec3& normal, const Vec3& relative_velocity,
                           double distance, double kernel_value, double boundary_volume,
                           double core_radius, double scale) {
  if (!(kernel_value > 0.0) || !(boundary_volume > 0.0))
    throw std::invalid_argument("paperShedVortex: W(d_sj) and V_s must be positive");
  ShedVortex out;
  // Eq. 6.
  out.vorticity =
      cross(normal, relative_velocity) * (reynolds * distance / (kernel_value * boundary_volume));
  // Eq. 7.
  out.circulation = scale * norm(out.vorticity) * std::numbers::pi * core_radius * core_radius;
  return out;
}

double coreSpeedCirculation(double core_radius, double max_core_speed) {
  // u(r) = Gamma r / (2 pi (r^2 + delta^2)) peaks at r = delta with Gamma / (4 pi delta).
  return 4.0 * std::numbers::pi * core_radius * max_core_speed;
}

ShedVortex physicalShedVortex(const Vec3& normal, const Vec3& edge_velocity,
                              double emission_frequency) {
  if (!(emission_frequency > 0.0))
    throw std::invalid_argument("physicalShedVortex: the emission frequency must be positive");
  ShedVortex out;
  const Vec3 axis = cross(normal, edge_velocity);
  const double length = norm(axis);
  out.vorticity = length > 0.0 ? axis / length : Vec3{};
  const double speed = norm(edge_velocity);
  out.circulation = speed * speed / (2.0 * emission_frequency);
  return out;
}

}  // namespace wake
