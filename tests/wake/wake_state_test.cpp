// synthesis/wake_state.h: the wake lives in a component of the state, not in the core. A hand-built
// state has none until a wake stage asks for it (reading one through a const state throws); the
// scene builder gives every run one, so plain WCSPH's output and checkpoint read an empty wake
// with the scene's parameters, and the filament variant's elements are found there.
#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

TEST(WakeState, AbsentFromAHandBuiltStateUntilAStageCreatesIt) {
  const Domain box{{0, 0, 0}, {1, 1, 1}};
  SimulationState state(SphParameters{}, TimeStepParameters{}, box, box);
  const SimulationState& read_only = state;
  EXPECT_THROW(wakeState(read_only), std::logic_error);
  WakeState& created = wakeState(state);
  EXPECT_EQ(created.filaments.filamentCount(), 0u);
  EXPECT_GT(created.region.min.x, created.region.max.x);  // Cv starts empty
  EXPECT_EQ(&wakeState(read_only), &created);
}

TEST(WakeState, EveryRunHasOneWithTheScenesParameters) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"]["core_radius"] = 0.0375;
  const SceneConfig scene = parseScene(doc, test::scenePath("cylinder_static_quick"));
  Simulation plain(scene, "wcsph", makeDefaultRegistry(), 1);
  EXPECT_EQ(wakeState(std::as_const(plain).state()).parameters.core_radius, 0.0375);
  EXPECT_EQ(wakeState(std::as_const(plain).state()).filaments.filamentCount(), 0u);
  EXPECT_GT(wakeState(std::as_const(plain).state()).next_emission_time, 0.0);  // 1 / f, set
  Simulation filament(scene, "filament", makeDefaultRegistry(), 1);
  plain.step();
  filament.step();
  // The filament variant's wake stage put this step's Cv behind the cylinder into the
  // component; plain WCSPH has no wake stage, so its Cv stays empty.
  const Domain& cv = wakeState(std::as_const(filament).state()).region;
  EXPECT_LT(cv.min.x, cv.max.x);
  EXPECT_GT(wakeState(std::as_const(filament).state()).diagnostics.liquid_in_region, 0u);
  const Domain& none = wakeState(std::as_const(plain).state()).region;
  EXPECT_GT(none.min.x, none.max.x);
}

}  // namespace
}  // namespace wake
