// The variant registry and the stage pipeline: names, order, Table 1 columns, timing sums.
#include <gtest/gtest.h>

#include "core/pipeline.h"
#include "core/simulation_state.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

TEST(VariantRegistry, KnowsWcsphAndRejectsUnknownNames) {
  const VariantRegistry r = makeDefaultRegistry();
  const std::vector<std::string> names = r.names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "wcsph");
  try {
    r.find("wcsp");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: wcsph"), std::string::npos);
  }
  VariantRegistry copy = r;
  EXPECT_THROW(copy.add({"wcsph", "", "", nullptr}), std::invalid_argument);
}

TEST(Pipeline, WcsphHasNoWakeOrSurfaceTensionStagesAndTimesAddUp) {
  Simulation sim(loadSceneFile(test::scenePath("dam_break_quick")), "wcsph", makeDefaultRegistry(),
                 2);
  for (const Stage& s : sim.pipeline().stages()) {
    EXPECT_NE(s.column, TimingColumn::kTurbulentWakeSynthesis) << s.name;
    EXPECT_NE(s.column, TimingColumn::kSurfaceTension) << s.name;
  }
  EXPECT_TRUE(sim.pipeline().has("boundary neighbourhoods"));
  sim.step();
  const StepTimes& t = sim.lastTimes();
  ASSERT_EQ(t.stage_ms.size(), sim.pipeline().stages().size());
  double sum = 0.0;
  for (double ms : t.column_ms) sum += ms;
  EXPECT_NEAR(sum, t.total_ms, 1e-9);
  EXPECT_EQ(t.column_ms[2], 0.0);
  EXPECT_GT(t.column_ms[0], 0.0);
}

TEST(Pipeline, RunsStagesInOrder) {
  std::vector<std::string> log;
  Pipeline p;
  p.append({"a", TimingColumn::kSphSolver, [&](SimulationState&) { log.push_back("a"); }});
  p.append({"b", TimingColumn::kSurfaceTension, [&](SimulationState&) { log.push_back("b"); }});
  SimulationState state({}, {}, {{0, 0, 0}, {1, 1, 1}}, {{0, 0, 0}, {1, 1, 1}});
  StepTimes times;
  p.run(state, times);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(times.stage_ms.size(), 2u);
  EXPECT_EQ(p.indexOf("a"), 0u);
  EXPECT_EQ(p.indexOf("b"), 1u);
  EXPECT_EQ(p.indexOf("c"), 2u);  // absent: one past the last
}

}  // namespace
}  // namespace wake
