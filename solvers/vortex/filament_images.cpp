#include "vortex/filament_images.h"

#include <algorithm>
#include <vector>

namespace wake {
namespace {

// The mirror of `nodes` in z = p, reversed so that the image's vorticity is the reflection's
// (vorticity is a pseudovector: its horizontal part flips under a horizontal mirror). Segment
// k -> k + 1 of the reversed polygon is segment n - 2 - k of the original run backwards, and the
// closing one (n - 1 -> 0) is the original's closing one, so the flags follow the same way.
void mirror(std::span<const Vec3> nodes, std::span<const std::uint8_t> enabled, double p,
            std::vector<Vec3>& out_nodes, std::vector<std::uint8_t>& out_enabled) {
  const std::size_t n = nodes.size();
  out_nodes.resize(n);
  out_enabled.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = nodes[n - 1 - k];
    out_nodes[k] = {x.x, x.y, 2.0 * p - x.z};
  }
  for (std::size_t k = 0; k + 1 < n; ++k) out_enabled[k] = enabled[n - 2 - k];
  out_enabled[n - 1] = enabled[n - 1];
}

}  // namespace

void addMirrorImages(const FilamentSet& in, double floor_z, FilamentSet& out) {
  out.clear();
  const std::span<const std::uint8_t> flags = in.segmentEnabled();
  std::vector<Vec3> floor_nodes, lid_nodes, second_nodes;
  std::vector<std::uint8_t> floor_flags, lid_flags, second_flags;
  for (const Filament& f : in.filaments()) {
    const std::span<const Vec3> nodes = in.nodes().subspan(f.first_node, f.node_count);
    const std::span<const std::uint8_t> enabled = flags.subspan(f.first_node, f.node_count);
    double lid = floor_z;
    for (const Vec3& x : nodes) lid = std::max(lid, x.z);
    out.add(nodes, f.circulation, f.core_radius, enabled);
    mirror(nodes, enabled, floor_z, floor_nodes, floor_flags);
    out.add(floor_nodes, f.circulation, f.core_radius, floor_flags);
    mirror(nodes, enabled, lid, lid_nodes, lid_flags);
    out.add(lid_nodes, f.circulation, f.core_radius, lid_flags);
    mirror(floor_nodes, floor_flags, lid, second_nodes, second_flags);
    out.add(second_nodes, f.circulation, f.core_radius, second_flags);
    mirror(lid_nodes, lid_flags, floor_z, second_nodes, second_flags);
    out.add(second_nodes, f.circulation, f.core_radius, second_flags);
  }
}

}  // namespace wake
