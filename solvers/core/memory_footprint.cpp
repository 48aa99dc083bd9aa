#include "core/memory_footprint.h"

#include "core/simulation_state.h"

namespace wake {
namespace {

template <class T>
double held(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

double listBytes(const NeighbourLists& lists) {
  return static_cast<double>(lists.bytes());
}

double boundaryBytes(const BoundaryParticles& b) {
  return held(b.position) + held(b.velocity) + held(b.normal) + held(b.volume) +
         held(b.known_volume) + held(b.psi) + held(b.body) + held(b.characteristic_length) +
         held(b.fill_scale) + held(b.density) + held(b.pressure);
}

}  // namespace

std::vector<MemoryPart> memoryFootprint(const SimulationState& state) {
  std::vector<MemoryPart> parts;
  LiquidParticles::forEachColumn(state.liquid, [&](const FieldInfo& info, const auto& column) {
    parts.push_back({std::string(info.name), held(column)});
  });
  parts.push_back({"boundary particles", boundaryBytes(state.boundary)});
  parts.push_back({"liquid neighbours", listBytes(state.liquid_neighbours)});
  parts.push_back({"boundary neighbours", listBytes(state.boundary_neighbours)});
  parts.push_back({"liquid grid", static_cast<double>(state.liquid_grid.bytes())});
  parts.push_back({"boundary grid", static_cast<double>(state.boundary_grid.bytes())});
  double moving = 0.0;
  for (const MovingBody& body : state.moving_bodies) moving += held(body.reference);
  parts.push_back({"moving bodies", moving});
  return parts;
}

double totalBytes(const std::vector<MemoryPart>& parts) {
  double total = 0.0;
  for (const MemoryPart& p : parts) total += p.bytes;
  return total;
}

}  // namespace wake
