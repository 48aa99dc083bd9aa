// Per-particle fields that a stage adds to the liquid (the wake's u', the micropolar model's
// micro-rotation, a new variant's own field): declared by the stage with a typed key, stored as
// one column beside LiquidParticles' SPH fields, and kept in step with them by add, permute and
// removeIf. Only declared fields exist, so a variant pays for no field it does not use.
//
// A key is a constant in the owning stage's header:
//   inline constexpr ParticleField<Vec3> kMicroRotation{{"micro_rotation", "rad/s", "...",
//                                                        kPerFrame | kInCheckpoint}};
// Lookups compare names over a short list: stages look a field up once per call, never per
// particle. A reference to a column stays valid when other fields are declared (the entries sit
// in a deque); permute and removeIf swap or resize a column, so references are re-read after them.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/field_info.h"

namespace wake {

// The typed key of a per-particle field. T is double, Vec3, std::uint8_t or std::uint32_t.
template <class T>
struct ParticleField {
  FieldInfo info;
};

class ParticleFields {
 public:
  struct Entry {
    FieldInfo info;
    Column values;
  };

  // The column of `key`, created with `rows` zero values on first use. Throws std::logic_error
  // if a field of that name was declared with another value type.
  template <class T>
  std::vector<T>& declare(const ParticleField<T>& key, std::size_t rows) {
    if (std::vector<T>* found = find(key)) return *found;
    entries_.push_back({key.info, std::vector<T>(rows)});
    return std::get<std::vector<T>>(entries_.back().values);
  }

  // The column of `key`, or nullptr if no stage declared it.
  template <class T>
  std::vector<T>* find(const ParticleField<T>& key) {
    for (Entry& e : entries_)
      if (e.info.name == key.info.name) return typed<T>(e);
    return nullptr;
  }
  template <class T>
  const std::vector<T>* find(const ParticleField<T>& key) const {
    for (const Entry& e : entries_)
      if (e.info.name == key.info.name) return typed<T>(e);
    return nullptr;
  }

  std::deque<Entry>& entries() { return entries_; }
  const std::deque<Entry>& entries() const { return entries_; }

  void appendZeroRow();
  void permute(std::span<const std::uint32_t> order);
  void removeIf(std::span<const std::uint8_t> remove);

 private:
  template <class T, class E>  // E: Entry or const Entry
  static auto* typed(E& e) {
    if (auto* v = std::get_if<std::vector<T>>(&e.values)) return v;
    throw std::logic_error("particle field '" + std::string(e.info.name) +
                           "' was declared with another value type");
  }

  std::deque<Entry> entries_;
};

}  // namespace wake
