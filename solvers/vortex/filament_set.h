// A set of closed vortex filaments (paper section 4.1, Fig. 3): polygons of nodes, each with a
// circulation Gamma, a core radius delta and one on/off flag per segment (the sign function, Eq.
// 5).
//
// Layout: all nodes of all filaments in one contiguous array (3 x N column-major through Vec3),
// filament f owning nodes [first, first + count). Segment k of a filament runs from its node k to
// node k + 1, the last one closing the polygon back to node 0, so segment and node indices
// coincide and the flags are one array parallel to the nodes.
// Units: positions in m, Gamma in m^2/s, delta in m.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.h"

namespace wake {

struct Filament {
  std::size_t first_node = 0;  // index of node 0 in FilamentSet::nodes()
  std::size_t node_count = 0;  // = segment count (closed polygon), >= 2
  double circulation = 0;      // Gamma, m^2/s; positive for the right-hand sense of the nodes
  double core_radius = 0;      // delta of the Rosenhead-Moore kernel, m, > 0
};

class FilamentSet {
 public:
  // Appends a closed polygon through `nodes` (>= 2 positions, m). `segment_enabled` is empty
  // (all segments on) or has one flag per node (flag k switches segment k -> k+1).
  // Returns the new filament's index. Throws std::invalid_argument on bad sizes or delta <= 0.
  std::size_t add(std::span<const Vec3> nodes, double circulation, double core_radius,
                  std::span<const std::uint8_t> segment_enabled = {});

  // Appends a polygon whose segments longer than `max_segment_length` (Ld, m) are switched off,
  // the paper's sign(p_j, p_j+1) of Eq. 5, evaluated once here and kept for the filament's life.
  std::size_t addGatedByLength(std::span<const Vec3> nodes, double circulation, double core_radius,
                               double max_segment_length);

  // Removes filaments whose flag in `remove` (one per filament) is set, keeping the order.
  void removeIf(std::span<const std::uint8_t> remove);
  void clear();

  // Splits every enabled segment longer than max_length (m, > 0) into equal pieces no longer
  // than it (new nodes on the straight segment, so the induced field changes only by the better
  // quadrature). Advected filaments stretch; the midpoint rule of Eq. 10 is accurate only while
  // segments stay below about delta (validation/vortex_ring), and a stretched segment's midpoint
  // term grows with its length. Disabled segments stay as they are. Returns the nodes added.
  std::size_t refine(double max_length);

  std::size_t filamentCount() const { return filaments_.size(); }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t enabledSegmentCount() const;

  const Filament& filament(std::size_t f) const { return filaments_[f]; }
  std::span<const Filament> filaments() const { return filaments_; }

  // All nodes, N positions in m; writable so an integrator can advect them in place.
  std::span<Vec3> nodes() { return nodes_; }
  std::span<const Vec3> nodes() const { return nodes_; }
  std::span<const Vec3> nodes(std::size_t f) const;

  // One flag per node: 1 if the segment starting at that node induces velocity.
  std::span<const std::uint8_t> segmentEnabled() const { return enabled_; }

  // Index of the node a segment starting at global node `node` of filament `f` ends at.
  std::size_t nextNode(const Filament& f, std::size_t node) const {
    return node + 1 == f.first_node + f.node_count ? f.first_node : node + 1;
  }

 private:
  std::vector<Vec3> nodes_;
  std::vector<std::uint8_t> enabled_;
  std::vector<Filament> filaments_;
};

}  // namespace wake
