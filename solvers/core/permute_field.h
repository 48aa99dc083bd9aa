// Re-ordering a structure of arrays: every array of the structure is permuted with the same
// order, so that index i stays one element in all of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace wake {

// New field[k] = old field[order[k]]; order is a permutation of 0..field.size()-1. The copy
// goes through a scratch array that is swapped in (one allocation per call).
template <class T>
void permuteField(std::vector<T>& field, std::span<const std::uint32_t> order) {
  std::vector<T> scratch(field.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}

}  // namespace wake
