#include "synthesis/induced_velocity_superposition.h"

#include <algorithm>

#include "synthesis/wake_region.h"

namespace wake {

void removeInducedVelocity(LiquidParticles& liquid, WakeParameters::Superposition mode) {
  std::vector<Vec3>& induced = liquid.field(kInducedVelocity);
  if (mode == WakeParameters::Superposition::kReplace)
    for (std::size_t i = 0; i < liquid.size(); ++i) liquid.velocity[i] -= induced[i];
  std::fill(induced.begin(), induced.end(), Vec3{});
}

SuperpositionResult addInducedVelocity(LiquidParticles& liquid, const Domain& region,
                                       const InducedVelocityField& field, SuperpositionWork& work,
                                       double taper) {
  work.slots.clear();
  work.points.clear();
  for (std::size_t i = 0; i < liquid.size(); ++i)
    if (region.contains(liquid.position[i])) {
      work.slots.push_back(static_cast<std::uint32_t>(i));
      work.points.push_back(liquid.position[i]);
    }
  SuperpositionResult result;
  result.liquid_in_region = work.slots.size();
  if (!field || work.points.empty()) return result;
  work.induced.assign(work.points.size(), Vec3{});
  field(work.points, work.induced);
  std::vector<Vec3>& induced = liquid.field(kInducedVelocity);
  for (std::size_t q = 0; q < work.slots.size(); ++q) {
    const std::uint32_t i = work.slots[q];
    if (taper > 0.0) work.induced[q] = work.induced[q] * taperWeight(region, work.points[q], taper);
    liquid.velocity[i] += work.induced[q];
    induced[i] = work.induced[q];
    result.max_induced_speed = std::max(result.max_induced_speed, norm(work.induced[q]));
  }
  return result;
}

SuperpositionResult reapplyInducedVelocity(LiquidParticles& liquid, const Domain& region,
                                           std::span<const Vec3> saved) {
  SuperpositionResult result;
  std::vector<Vec3>& induced = liquid.field(kInducedVelocity);
  for (std::size_t i = 0; i < liquid.size(); ++i) {
    if (!region.contains(liquid.position[i])) continue;
    ++result.liquid_in_region;
    liquid.velocity[i] += saved[i];
    induced[i] = saved[i];
    result.max_induced_speed = std::max(result.max_induced_speed, norm(saved[i]));
  }
  return result;
}

}  // namespace wake
