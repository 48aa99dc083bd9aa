// The paper's method as printed on the quick static cylinder: section loops (wake.emission
// "sections") with Eqs. 6-7's circulation (wake.circulation "paper", scale 1). As printed,
// Eq. 7 gives 1e5-2e7 m^4/s at the first event (t = 0.2 s) and the liquid next to a loop is
// sent to 8e5 m/s; with the core-speed limit (wake.paper_core_speed, default 0.1 |v0|) the run
// goes on past the first events with every filament at the limit and the liquid's speed bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <string>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/shed_circulation.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

SceneConfig paperAsPrinted(double core_speed) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"]["emission"] = "sections";
  doc["wake"]["circulation"] = "paper";
  doc["wake"]["paper_scale"] = 1.0;
  if (core_speed >= 0.0) doc["wake"]["paper_core_speed"] = core_speed;
  return parseScene(doc, test::scenePath("cylinder_static_quick"));
}

struct Outcome {
  bool faulted = false;
  std::string message;
  double fault_time = 0.0;
  double max_speed = 0.0;     // max |v| over the liquid, every step
  double max_gamma = 0.0;     // largest circulation of an alive filament, m^2/s
  std::uint64_t emitted = 0;  // filaments born
};

Outcome runUntil(Simulation& sim, double end_time) {
  Outcome r;
  SimulationState& s = sim.state();
  while (s.time < end_time) {
    try {
      sim.step();
    } catch (const std::exception& e) {
      r.faulted = true, r.message = e.what(), r.fault_time = s.time;
      return r;
    }
    r.max_speed = std::max(r.max_speed, s.stats.max_speed);
    r.emitted += wakeState(s).diagnostics.elements_emitted;
    for (const Filament& f : wakeState(s).filaments.filaments())
      r.max_gamma = std::max(r.max_gamma, f.circulation);
  }
  return r;
}

// Eq. 7 as printed (paper_core_speed 0): the first event's loops stop the run, within a step
// or two of t = 0.2 s, with the speed blow-up (|v| > c = 40 m/s) of the fault check.
TEST(PaperCirculationScene, AsPrintedFaultsAtTheFirstEvent) {
  Simulation sim(paperAsPrinted(0.0), "filament", makeDefaultRegistry(), 1);
  const Outcome r = runUntil(sim, 1.0);
  ASSERT_TRUE(r.faulted) << "ran to 1 s with Gamma up to " << r.max_gamma;
  EXPECT_NE(r.message.find("speed blow-up"), std::string::npos) << r.message;
  EXPECT_NEAR(r.fault_time, 0.2, 0.02) << r.message;
  RecordProperty("outcome", r.message);
}

// The default limit: five events (t = 0.2 ... 1.0 s, 10 filaments measured) and no fault.
// Every filament carries the limit 4 pi delta 0.1 |v0| = 0.471 m^2/s (delta = h/2 = 0.25 m,
// |v0| = 1.5 m/s): Eq. 7 exceeds it 1,900-fold or more at every point (930 m^4/s the least,
// over 16 s).
// Speed bound: c / 4 = 10 m/s, where the weakly compressible liquid's density error (about
// Mach^2) reaches 6 %; beyond it the liquid is no longer the solver's (as printed, the first
// event gives 8e5 m/s). Measured: 3.3 m/s by 1 s, 3.0 m/s before the first event (the start),
// 4.6 m/s over the whole 16 s.
TEST(PaperCirculationScene, LimitedCoreSpeedRunsPastTheFirstEvents) {
  const SceneConfig scene = paperAsPrinted(-1.0);
  const WakeParameters& w = scene.section<WakeParameters>();
  ASSERT_EQ(w.paper_core_speed, 0.1);
  const double limit = coreSpeedCirculation(w.core_radius, 0.1 * norm(w.flow_velocity));
  EXPECT_NEAR(limit, 4.0 * std::numbers::pi * 0.25 * 0.15, 1e-12);
  Simulation sim(scene, "filament", makeDefaultRegistry(), 1);
  const Outcome r = runUntil(sim, 1.05);
  std::printf("t = %.3f s: %llu filaments emitted, max |v| %.3f m/s, max Gamma %.4f m^2/s\n",
              sim.state().time, static_cast<unsigned long long>(r.emitted), r.max_speed,
              r.max_gamma);
  ASSERT_FALSE(r.faulted) << r.message;
  EXPECT_GE(r.emitted, 5u);
  EXPECT_NEAR(r.max_gamma, limit, 1e-12 * limit);
  EXPECT_LT(r.max_speed, 0.25 * sim.state().sph.speed_of_sound);
}

}  // namespace
}  // namespace wake
