#include "vortex/filament_set.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wake {

std::size_t FilamentSet::add(std::span<const Vec3> nodes, double circulation, double core_radius,
                             std::span<const std::uint8_t> segment_enabled) {
  if (nodes.size() < 2) throw std::invalid_argument("FilamentSet::add: need at least 2 nodes");
  if (!segment_enabled.empty() && segment_enabled.size() != nodes.size()) {
    throw std::invalid_argument("FilamentSet::add: need one segment flag per node");
  }
  // The Rosenhead-Moore core is what keeps Eq. 10 finite on the filament, so it must be positive.
  if (!(core_radius > 0.0)) throw std::invalid_argument("FilamentSet::add: core radius <= 0");

  Filament f;
  f.first_node = nodes_.size();
  f.node_count = nodes.size();
  f.circulation = circulation;
  f.core_radius = core_radius;
  nodes_.insert(nodes_.end(), nodes.begin(), nodes.end());
  if (segment_enabled.empty()) {
    enabled_.insert(enabled_.end(), nodes.size(), std::uint8_t{1});
  } else {
    for (std::uint8_t e : segment_enabled) enabled_.push_back(e != 0 ? 1 : 0);
  }
  filaments_.push_back(f);
  return filaments_.size() - 1;
}

std::size_t FilamentSet::addGatedByLength(std::span<const Vec3> nodes, double circulation,
                                          double core_radius, double max_segment_length) {
  std::vector<std::uint8_t> enabled(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec3& next = nodes[k + 1 == nodes.size() ? 0 : k + 1];
    enabled[k] = norm(next - nodes[k]) <= max_segment_length ? 1 : 0;  // Eq. 5
  }
  return add(nodes, circulation, core_radius, enabled);
}

void FilamentSet::removeIf(std::span<const std::uint8_t> remove) {
  if (remove.size() != filaments_.size()) {
    throw std::invalid_argument("FilamentSet::removeIf: need one flag per filament");
  }
  std::size_t kept_filaments = 0;
  std::size_t kept_nodes = 0;
  for (std::size_t i = 0; i < filaments_.size(); ++i) {
    if (remove[i] != 0) continue;
    Filament f = filaments_[i];
    // Compacting forwards is safe: the destination never overtakes the source.
    std::copy_n(nodes_.begin() + static_cast<std::ptrdiff_t>(f.first_node), f.node_count,
                nodes_.begin() + static_cast<std::ptrdiff_t>(kept_nodes));
    std::copy_n(enabled_.begin() + static_cast<std::ptrdiff_t>(f.first_node), f.node_count,
                enabled_.begin() + static_cast<std::ptrdiff_t>(kept_nodes));
    f.first_node = kept_nodes;
    kept_nodes += f.node_count;
    filaments_[kept_filaments++] = f;
  }
  filaments_.resize(kept_filaments);
  nodes_.resize(kept_nodes);
  enabled_.resize(kept_nodes);
}

std::size_t FilamentSet::refine(double max_length) {
  if (!(max_length > 0.0)) throw std::invalid_argument("FilamentSet::refine: max_length <= 0");
  std::vector<Vec3> nodes;
  std::vector<std::uint8_t> enabled;
  nodes.reserve(nodes_.size());
  enabled.reserve(nodes_.size());
  for (Filament& f : filaments_) {
    const std::size_t first = nodes.size();
    for (std::size_t k = f.first_node; k < f.first_node + f.node_count; ++k) {
      const Vec3 a = nodes_[k];
      const Vec3 t = nodes_[nextNode(f, k)] - a;
      // A switched-off segment induces nothing, however long; splitting it would only cost.
      const auto pieces =
          enabled_[k] ? static_cast<std::size_t>(std::ceil(norm(t) / max_length)) : std::size_t{1};
      for (std::size_t p = 0; p < std::max<std::size_t>(pieces, 1); ++p) {
        nodes.push_back(a + t * (static_cast<double>(p) / static_cast<double>(pieces)));
        enabled.push_back(enabled_[k]);
      }
    }
    f.first_node = first;
    f.node_count = nodes.size() - first;
  }
  const std::size_t added = nodes.size() - nodes_.size();
  nodes_.swap(nodes);
  enabled_.swap(enabled);
  return added;
}

void FilamentSet::clear() {
  nodes_.clear();
  enabled_.clear();
  filaments_.clear();
}

std::size_t FilamentSet::enabledSegmentCount() const {
  return static_cast<std::size_t>(std::count(enabled_.begin(), enabled_.end(), std::uint8_t{1}));
}

std::span<const Vec3> FilamentSet::nodes(std::size_t f) const {
  const Filament& fil = filaments_[f];
  return std::span<const Vec3>(nodes_).subspan(fil.first_node, fil.node_count);
}

}  // namespace wake
