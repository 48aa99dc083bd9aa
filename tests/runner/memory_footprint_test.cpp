// core/memory_footprint.h on a built scene: each liquid field's part is its capacity times its
// element size, a field a variant declares is a part of its own, the neighbour lists count
// their 4-byte indices, and the total is the sum of the parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/memory_footprint.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

const MemoryPart& part(const std::vector<MemoryPart>& parts, const std::string& name) {
  auto it =
      std::find_if(parts.begin(), parts.end(), [&](const MemoryPart& p) { return p.name == name; });
  if (it == parts.end()) throw std::out_of_range("no part " + name);
  return *it;
}

TEST(MemoryFootprint, PartsAreTheArraysTheStateHolds) {
  Simulation sim(loadSceneFile(test::scenePath("hydrostatic_quick")), "micropolar",
                 makeDefaultRegistry(), 1);
  sim.step();
  const SimulationState& s = sim.state();
  const std::vector<MemoryPart> parts = memoryFootprint(s);
  EXPECT_EQ(part(parts, "positions").bytes,
            static_cast<double>(s.liquid.position.capacity() * sizeof(Vec3)));
  EXPECT_EQ(part(parts, "id").bytes,
            static_cast<double>(s.liquid.id.capacity() * sizeof(std::uint32_t)));
  // The variant's declared field, 24 B per particle at least.
  EXPECT_GE(part(parts, "micro_rotation").bytes, 24.0 * static_cast<double>(s.liquid.size()));
  // Liquid neighbours: 4 B per pair at least (self included), plus the offsets.
  EXPECT_GE(part(parts, "liquid neighbours").bytes,
            4.0 * static_cast<double>(s.liquid_neighbours.totalPairs() + s.liquid.size()));
  EXPECT_GT(part(parts, "liquid grid").bytes, 32.0 * static_cast<double>(s.liquid.size()) - 1.0);
  double sum = 0.0;
  for (const MemoryPart& p : parts) sum += p.bytes;
  EXPECT_EQ(totalBytes(parts), sum);
  EXPECT_EQ(parts.back().name, "moving bodies");
  EXPECT_EQ(parts.back().bytes, 0.0);  // nothing moves in the tank
}

}  // namespace
}  // namespace wake
