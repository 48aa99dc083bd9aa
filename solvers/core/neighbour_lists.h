// Neighbour lists in compressed-row form, split into parts: the neighbours of query i are the
// entries offsets[i] .. offsets[i+1]) of the concatenation of the parts, indices into the point
// set the grid was built on. NeighbourSearch::query writes one part per thread, each into a
// buffer that thread keeps between calls, so no list is copied into place or held twice (one
// array would need threads 1..'s shares copied into it each call: about 70 B per particle and a
// pass over the lists at two threads; docs/performance.md "Memory per particle").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace wake {

struct NeighbourLists {
  // One thread's share: the lists of queries first_query.. (up to the next part's first_query),
  // entries first_pair.. of the concatenation. `buffer` only grows between calls (so steady state
  // faults no pages in and writes no zero fill); its entries past the part's end are stale.
  struct Part {
    std::size_t first_query = 0;
    std::size_t first_pair = 0;
    std::vector<std::uint32_t> buffer;
  };

  std::vector<std::uint32_t> offsets;  // size queries + 1, positions in the concatenation
  std::vector<Part> parts;             // in query order; parts.front().first_query == 0

  std::size_t queryCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t totalPairs() const { return offsets.empty() ? 0 : offsets.back(); }

  std::span<const std::uint32_t> of(std::size_t i) const {
    std::size_t p = parts.size() - 1;
    while (parts[p].first_query > i) --p;  // 1-2 parts: one or two comparisons
    const std::uint32_t* base = parts[p].buffer.data() - parts[p].first_pair;
    return {base + offsets[i], base + offsets[i + 1]};
  }

  // Part p's entries (its queries' lists, back to back).
  std::span<const std::uint32_t> partEntries(std::size_t p) const {
    const std::size_t end = p + 1 < parts.size() ? parts[p + 1].first_pair : totalPairs();
    return {parts[p].buffer.data(), end - parts[p].first_pair};
  }

  // Calls f(index) for every entry of every list, in query order.
  template <class F>
  void forEachEntry(F&& f) const {
    for (std::size_t p = 0; p < parts.size(); ++p)
      for (const std::uint32_t k : partEntries(p)) f(k);
  }

  // Every entry in query order, as one array (tests and diagnostics; the lists are not stored so).
  std::vector<std::uint32_t> flattened() const {
    std::vector<std::uint32_t> all;
    all.reserve(totalPairs());
    forEachEntry([&](std::uint32_t k) { all.push_back(k); });
    return all;
  }

  // Makes the lists one part for a caller that fills them itself: sets offsets (queries + 1
  // entries, non-decreasing from 0) and returns the buffer to write offsets.back() entries into.
  std::vector<std::uint32_t>& assignSinglePart(std::vector<std::uint32_t> new_offsets) {
    offsets = std::move(new_offsets);
    parts.resize(1);
    parts[0].first_query = 0;
    parts[0].first_pair = 0;
    if (parts[0].buffer.size() < totalPairs()) parts[0].buffer.resize(totalPairs());
    return parts[0].buffer;
  }

  // Bytes held (capacity), every part's buffer included.
  std::size_t bytes() const {
    std::size_t b = offsets.capacity() * sizeof(std::uint32_t) + parts.capacity() * sizeof(Part);
    for (const Part& part : parts) b += part.buffer.capacity() * sizeof(std::uint32_t);
    return b;
  }
};

}  // namespace wake
