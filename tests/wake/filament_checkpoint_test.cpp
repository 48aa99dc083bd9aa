// Checkpoint and resume of the filament variant (experiments/runner/checkpoint.h): the static
// cylinder channel with Re0 = 500 and f = 10 / s, 50 steps (t ~ 0.24 s, filaments alive),
// checkpoint written and read back into a fresh Simulation, then 40 more steps both ways (across
// the event at 0.3 s and a Z-order re-sort at step 60): liquid and filament nodes bit-identical.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <variant>

#include "../runner/scene_paths.h"
#include "core/induced_velocity.h"
#include "runner/checkpoint.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

SceneConfig lowReynoldsCylinder() {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"emission_frequency", 10.0}};
  return parseScene(doc, test::scenePath("cylinder_static_quick"));
}

TEST(FilamentCheckpoint, ResumedRunIsBitIdentical) {
  const SceneConfig scene = lowReynoldsCylinder();
  Simulation full(scene, "filament", makeDefaultRegistry(), 1);
  for (int k = 0; k < 50; ++k) full.step();
  const std::string path =
      (std::filesystem::temp_directory_path() / "wake_filament_checkpoint.ckpt").string();
  writeCheckpoint(path, makeCheckpoint(full, 1.0, 1.0));
  const Checkpoint c = readCheckpoint(path);
  const StoredGroup* stored = c.group("filaments");
  ASSERT_NE(stored, nullptr);
  ASSERT_GT(storedColumn<std::uint64_t>(stored->columns, "count").size(), 0u);
  EXPECT_EQ(storedColumn<Vec3>(stored->columns, "nodes").size(),
            wakeState(full.state()).filaments.nodeCount());
  EXPECT_EQ(storedColumn<double>(stored->columns, "next_emission_time"),
            std::vector<double>{wakeState(full.state()).next_emission_time});
  EXPECT_EQ(c.liquidColumn<Vec3>("induced_velocity"), full.state().liquid.field(kInducedVelocity));

  Simulation resumed(parseScene(nlohmann::json::parse(c.scene_document), c.scene_origin), c.variant,
                     makeDefaultRegistry(), 1);
  ASSERT_EQ(c.variant, "filament");
  // A filament whose nodes lie outside the node array is refused and the state left as it was.
  Checkpoint damaged = c;
  for (StoredGroup& g : damaged.groups)
    for (StoredColumn& col : g.columns)
      if (col.name == "first") std::get<std::vector<std::uint64_t>>(col.values)[0] = 1u << 30;
  EXPECT_THROW(restoreCheckpoint(damaged, resumed.state()), CheckpointError);
  EXPECT_EQ(resumed.state().step, 0);
  EXPECT_EQ(wakeState(resumed.state()).filaments.filamentCount(), 0u);
  restoreCheckpoint(c, resumed.state());
  const double t_checkpoint = full.state().time;
  for (int k = 0; k < 40; ++k) {
    full.step();
    resumed.step();
  }
  const SimulationState& a = full.state();
  const SimulationState& b = resumed.state();
  ASSERT_LT(t_checkpoint, 0.3);
  ASSERT_GT(a.time, 0.3);  // an emission event after the checkpoint
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.liquid.size(), b.liquid.size());
  for (std::size_t i = 0; i < a.liquid.size(); ++i) {
    ASSERT_EQ(a.liquid.id[i], b.liquid.id[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.position[i], b.liquid.position[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.velocity[i], b.liquid.velocity[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.field(kInducedVelocity)[i], b.liquid.field(kInducedVelocity)[i])
        << "slot " << i;
  }
  ASSERT_EQ(wakeState(a).filaments.filamentCount(), wakeState(b).filaments.filamentCount());
  ASSERT_GT(wakeState(a).filaments.filamentCount(), 0u);
  for (std::size_t f = 0; f < wakeState(a).filaments.filamentCount(); ++f) {
    EXPECT_EQ(wakeState(a).filaments.filament(f).circulation,
              wakeState(b).filaments.filament(f).circulation);
    EXPECT_EQ(wakeState(a).filaments.filament(f).node_count,
              wakeState(b).filaments.filament(f).node_count);
  }
  ASSERT_EQ(wakeState(a).filaments.nodeCount(), wakeState(b).filaments.nodeCount());
  for (std::size_t k = 0; k < wakeState(a).filaments.nodeCount(); ++k) {
    ASSERT_EQ(wakeState(a).filaments.nodes()[k], wakeState(b).filaments.nodes()[k]) << "node " << k;
    ASSERT_EQ(wakeState(a).filaments.segmentEnabled()[k],
              wakeState(b).filaments.segmentEnabled()[k])
        << "node " << k;
  }
  EXPECT_EQ(wakeState(a).next_emission_time, wakeState(b).next_emission_time);
  EXPECT_EQ(wakeState(a).diagnostics.elements_emitted, wakeState(b).diagnostics.elements_emitted);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wake
