// Neighbour lists in compressed-row form: the neighbours of query i are
// indices[offsets[i] .. offsets[i+1]), indices into the point set the grid was built on.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace wake {

struct NeighbourLists {
  std::vector<std::uint32_t> offsets;  // size queries + 1
  std::vector<std::uint32_t> indices;  // size offsets.back()
  // Per-thread work space of NeighbourSearch::query, kept between calls; not part of the result.
  std::vector<std::vector<std::uint32_t>> scratch;

  std::size_t queryCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
  std::size_t totalPairs() const { return indices.size(); }
};

}  // namespace wake
