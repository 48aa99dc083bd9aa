// Liquid particles as a structure of arrays: one contiguous array per field, index i is one
// particle. Vector fields are std::vector<Vec3>, i.e. 3 x N column-major doubles.
//
// The SPH fields are members; a field that only some variants have (the wake's u', the micropolar
// model's micro-rotation) is declared by its stage through a key (core/particle_fields.h) and
// lives in `attached`. forEachColumn visits both kinds with their declarations, which is how
// the output, the XDMF sidecar, the checkpoint and the Python binding see the liquid.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/field_info.h"
#include "core/particle_fields.h"
#include "core/vec3.h"

namespace wake {

struct LiquidParticles {
  std::vector<Vec3> position;      // m
  std::vector<Vec3> velocity;      // m/s
  std::vector<Vec3> acceleration;  // m/s^2, rebuilt every step
  std::vector<double> mass;        // kg
  std::vector<double> density;     // kg/m^3
  std::vector<double> pressure;    // Pa
  std::vector<std::uint32_t> id;   // stable identity: survives re-sorting, used for output order
  ParticleFields attached;         // the fields stages declared, one value per particle each

  std::size_t size() const { return position.size(); }

  // Appends one particle at rest density with zero pressure (declared fields get a zero).
  void add(const Vec3& x, const Vec3& v, double m, double rho, std::uint32_t particle_id);

  // Re-orders every field so that new slot k holds old particle order[k]. order is a
  // permutation of 0..size()-1.
  void permute(std::span<const std::uint32_t> order);

  // Removes the particles whose flag is set, keeping the others' relative order.
  void removeIf(std::span<const std::uint8_t> remove);

  // The column of a stage's field, created (zero for every particle) on first use: what a
  // variant's pipeline factory calls, so that the field exists from the first frame on. Throws
  // std::logic_error if the name is one of the SPH fields'.
  template <class T>
  std::vector<T>& declare(const ParticleField<T>& key) {
    checkNotSphName(key.info.name);
    return attached.declare(key, size());
  }
  // The column of a stage's field, or nullptr if no stage declared it.
  template <class T>
  const std::vector<T>* find(const ParticleField<T>& key) const {
    return attached.find(key);
  }
  // The column of a declared field, what stages use; throws std::logic_error naming it if no
  // stage declared it (a pipeline that forgot to would otherwise grow the field mid-run).
  template <class T>
  const std::vector<T>& field(const ParticleField<T>& key) const {
    if (const std::vector<T>* found = attached.find(key)) return *found;
    throw undeclared(key.info.name);
  }
  template <class T>
  std::vector<T>& field(const ParticleField<T>& key) {
    if (std::vector<T>* found = attached.find(key)) return *found;
    throw undeclared(key.info.name);
  }

  // Calls f(info, column) for every field: the SPH fields in a fixed order, then the declared
  // ones in declaration order. `Self` is LiquidParticles or const LiquidParticles; `column` is a
  // (const) std::vector<T>& of the field's value type.
  template <class Self, class F>
  static void forEachColumn(Self& self, F&& f);

 private:
  static void checkNotSphName(std::string_view name);
  static std::logic_error undeclared(std::string_view name);
};

// The SPH fields' declarations (names as in the output's frames).
namespace liquid_field {
inline constexpr FieldInfo kId{"id", "1", "stable particle id; frame rows are sorted by it"};
inline constexpr FieldInfo kPosition{"positions", "m", "particle position"};
inline constexpr FieldInfo kVelocity{"velocities", "m/s", "particle velocity",
                                     kPerFrame | kInCheckpoint, "velocity"};
inline constexpr FieldInfo kAcceleration{"acceleration", "m/s^2", "acceleration of the last step",
                                         kInCheckpoint};
inline constexpr FieldInfo kMass{"mass", "kg", "particle mass", kInCheckpoint};
inline constexpr FieldInfo kDensity{"density", "kg/m^3", "summation density"};
inline constexpr FieldInfo kPressure{"pressure", "Pa", "equation of state pressure"};
}  // namespace liquid_field

template <class Self, class F>
void LiquidParticles::forEachColumn(Self& self, F&& f) {
  f(liquid_field::kId, self.id);
  f(liquid_field::kPosition, self.position);
  f(liquid_field::kVelocity, self.velocity);
  f(liquid_field::kAcceleration, self.acceleration);
  f(liquid_field::kMass, self.mass);
  f(liquid_field::kDensity, self.density);
  f(liquid_field::kPressure, self.pressure);
  for (auto& e : self.attached.entries())
    std::visit([&](auto& column) { f(e.info, column); }, e.values);
}

}  // namespace wake
