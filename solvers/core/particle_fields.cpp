#include "core/particle_fields.h"

#include "core/compact_field.h"
#include "core/permute_field.h"

namespace wake {

void ParticleFields::appendZeroRow() {
  for (Entry& e : entries_) std::visit([](auto& v) { v.emplace_back(); }, e.values);
}

void ParticleFields::permute(std::span<const std::uint32_t> order) {
  for (Entry& e : entries_) std::visit([&](auto& v) { permuteField(v, order); }, e.values);
}

void ParticleFields::removeIf(std::span<const std::uint8_t> remove) {
  for (Entry& e : entries_) std::visit([&](auto& v) { compactField(v, remove); }, e.values);
}

}  // namespace wake
