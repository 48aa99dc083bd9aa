// The wake variants at the edges of their parameters (docs/robustness.md, extremes table): each
// case either runs stably or stops with the fault check's diagnostic, never with a NaN in the
// state. Base: the quick static-cylinder channel (12 K liquid, 1 m cylinder).
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <string>

#include "core/fault_check.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "sph/time_step_control.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// The quick cylinder with the paper's own sampling (the extremes below are of Eqs. 5-7 and the
// section loops; the scene's default is the shedding mode) and `wake` on top.
nlohmann::json cylinderWith(const nlohmann::json& wake) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"]["emission"] = "sections";
  for (const auto& [key, value] : wake.items()) doc["wake"][key] = value;
  return doc;
}

bool finite(const SimulationState& s) {
  for (std::size_t i = 0; i < s.liquid.size(); ++i)
    if (!isFinite(s.liquid.position[i]) || !isFinite(s.liquid.velocity[i])) return false;
  for (const Vec3& x : wakeState(s).filaments.nodes())
    if (!isFinite(x)) return false;
  return true;
}

struct Outcome {
  int steps = 0;
  bool stopped = false;
  std::string message;
};

Outcome run(Simulation& sim, int steps) {
  Outcome o;
  for (int k = 0; k < steps; ++k) {
    try {
      sim.step();
    } catch (const SimulationFault& e) {
      o.stopped = true, o.message = e.what();
      break;
    } catch (const TimeStepViolation& e) {
      o.stopped = true, o.message = e.what();
      break;
    }
    ++o.steps;
    EXPECT_TRUE(finite(sim.state())) << "NaN/Inf after step " << o.steps;
  }
  return o;
}

// Re0 = 0: every wetted obstacle particle separates (checked against a brute-force count of
// obstacle particles with liquid within h); the run stays stable.
TEST(WakeExtremes, ZeroCriticalReynoldsMakesEveryWettedObstacleParticleSeparate) {
  Simulation sim(parseScene(cylinderWith({{"critical_reynolds", 0.0}}), "extreme.json"), "filament",
                 makeDefaultRegistry(), 2);
  const Outcome o = run(sim, 25);
  ASSERT_FALSE(o.stopped) << o.message;
  // The last step detected on the positions before its integration; redo it brute force there
  // is not possible after the fact, so take one more step and compare with the positions the
  // detection saw (the liquid grid's input = positions at the start of that step).
  const SimulationState& s = sim.state();
  const std::vector<Vec3> before = s.liquid.position;
  ASSERT_FALSE(run(sim, 1).stopped);
  std::size_t wetted = 0;
  const double h = s.kernel.supportRadius();
  for (std::size_t b = 0; b < s.boundary.size(); ++b) {
    if (s.boundary.body[b] == 0) continue;
    bool wet = false;
    for (const Vec3& x : before)
      if (norm(x - s.boundary.position[b]) < h) {
        wet = true;
        break;
      }
    wetted += wet;
  }
  EXPECT_GT(wetted, 300u);  // of 640 cylinder particles; the rest stand out of the water
  EXPECT_EQ(wakeState(s).diagnostics.separation_points, wetted);
}

// Re0 = 1e12: nothing separates, nothing is emitted, and the liquid is bit-identical to plain
// WCSPH (the wake stages then change no velocity).
TEST(WakeExtremes, HugeCriticalReynoldsGivesExactlyWcsph) {
  const SceneConfig scene = parseScene(cylinderWith({{"critical_reynolds", 1e12}}), "x.json");
  Simulation wake(scene, "filament", makeDefaultRegistry(), 2);
  Simulation plain(scene, "wcsph", makeDefaultRegistry(), 2);
  ASSERT_FALSE(run(wake, 40).stopped);
  ASSERT_FALSE(run(plain, 40).stopped);
  EXPECT_EQ(wakeState(wake.state()).filaments.filamentCount(), 0u);
  EXPECT_EQ(wakeState(wake.state()).diagnostics.separation_points, 0u);
  ASSERT_EQ(wake.state().liquid.size(), plain.state().liquid.size());
  for (std::size_t i = 0; i < plain.state().liquid.size(); ++i)
    ASSERT_EQ(wake.state().liquid.position[i], plain.state().liquid.position[i]) << "slot " << i;
}

// No obstacle, so Cv is empty: the wake variants run and equal WCSPH bit for bit.
TEST(WakeExtremes, EmptyWakeRegionGivesExactlyWcsph) {
  const SceneConfig scene = parseScene(test::sceneDocument("dam_break_quick"), "x.json");
  for (const char* variant : {"filament", "filament_st", "vortex_particle"}) {
    Simulation wake(scene, variant, makeDefaultRegistry(), 2);
    Simulation plain(scene, std::string(variant) == "filament_st" ? "wcsph_st" : "wcsph",
                     makeDefaultRegistry(), 2);
    ASSERT_FALSE(run(wake, 15).stopped) << variant;
    ASSERT_FALSE(run(plain, 15).stopped);
    EXPECT_EQ(wakeState(wake.state()).diagnostics.liquid_in_region, 0u);
    for (std::size_t i = 0; i < plain.state().liquid.size(); ++i)
      ASSERT_EQ(wake.state().liquid.position[i], plain.state().liquid.position[i])
          << variant << " slot " << i;
  }
}

// delta = 1e-9 m: the Rosenhead-Moore kernel is then almost the singular Biot-Savart law, and
// liquid next to a filament node sees velocities up to Gamma / (4 pi d); refinement stops at the
// section spacing, so the node count stays bounded.
TEST(WakeExtremes, VanishingCoreRadiusRunsOrStopsCleanly) {
  Simulation sim(parseScene(cylinderWith({{"core_radius", 1e-9}}), "extreme.json"), "filament",
                 makeDefaultRegistry(), 2);
  const Outcome o = run(sim, 150);
  if (o.stopped) {
    EXPECT_NE(o.message.find("blow-up"), std::string::npos) << o.message;
  }
  RecordProperty("outcome", o.stopped ? o.message : "ran " + std::to_string(o.steps) + " steps");
  std::printf("%zu nodes in %zu filaments after %d steps\n",
              wakeState(sim.state()).filaments.nodeCount(),
              wakeState(sim.state()).filaments.filamentCount(), o.steps);
  // Measured: 1,485 nodes in 16 filaments after the 150 steps (2 threads). Twice that bounds a
  // refinement that no longer stops at the section spacing long before memory would.
  EXPECT_LT(wakeState(sim.state()).filaments.nodeCount(), 3000u);
}

// Eq. 6-7 literally (paper mode, scale 1) gives circulations of ~1e2 m^4/s on this scene: the
// induced velocity exceeds the speed of sound and the fault check stops the run.
TEST(WakeExtremes, LiteralPaperCirculationStopsWithASpeedBlowUp) {
  Simulation sim(
      parseScene(
          cylinderWith({{"circulation", "paper"}, {"paper_scale", 1.0}, {"paper_core_speed", 0.0}}),
          "x.json"),
      "filament", makeDefaultRegistry(), 2);
  const Outcome o = run(sim, 400);
  ASSERT_TRUE(o.stopped) << "ran " << o.steps << " steps";
  EXPECT_NE(o.message.find("blow-up"), std::string::npos) << o.message;
  RecordProperty("outcome", o.message);
}

// A towed cylinder (Cv moves with it) with every wake variant: runs stably for 50 steps (past the
// first emission at 0.2 s).
TEST(WakeExtremes, TowedCylinderRunsWithEveryWakeVariant) {
  const SceneConfig scene = parseScene(test::sceneDocument("cylinder_moving_quick"), "x.json");
  for (const char* variant : {"filament", "filament_st", "vortex_particle"}) {
    Simulation sim(scene, variant, makeDefaultRegistry(), 2);
    const Outcome o = run(sim, 50);
    EXPECT_FALSE(o.stopped) << variant << ": " << o.message;
  }
}

}  // namespace
}  // namespace wake
