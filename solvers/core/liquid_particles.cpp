#include "core/liquid_particles.h"

#include <cassert>
#include <initializer_list>

#include "core/compact_field.h"
#include "core/permute_field.h"

namespace wake {

void LiquidParticles::checkNotSphName(std::string_view name) {
  for (const FieldInfo& sph : {liquid_field::kId, liquid_field::kPosition, liquid_field::kVelocity,
                               liquid_field::kAcceleration, liquid_field::kMass,
                               liquid_field::kDensity, liquid_field::kPressure})
    if (name == sph.name)
      throw std::logic_error("a stage declares the liquid field '" + std::string(name) +
                             "', which is an SPH field's name");
}

std::logic_error LiquidParticles::undeclared(std::string_view name) {
  return std::logic_error("no stage declared the liquid field '" + std::string(name) + "'");
}

void LiquidParticles::add(const Vec3& x, const Vec3& v, double m, double rho,
                          std::uint32_t particle_id) {
  position.push_back(x);
  velocity.push_back(v);
  acceleration.push_back({});
  mass.push_back(m);
  density.push_back(rho);
  pressure.push_back(0.0);
  id.push_back(particle_id);
  attached.appendZeroRow();
}

void LiquidParticles::permute(std::span<const std::uint32_t> order) {
  assert(order.size() == size());
  forEachColumn(*this, [&](const FieldInfo&, auto& column) { permuteField(column, order); });
}

void LiquidParticles::removeIf(std::span<const std::uint8_t> remove) {
  assert(remove.size() == size());
  forEachColumn(*this, [&](const FieldInfo&, auto& column) { compactField(column, remove); });
}

}  // namespace wake
