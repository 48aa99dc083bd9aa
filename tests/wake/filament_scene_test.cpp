// The filament variant on the static cylinder channel (cylinder_static_quick, 12 K liquid), with
// Re0 lowered to 500 so that separation points exist from the start (Re ~ 1,500 at v0 = 1.5 m/s,
// L = 1 m, mu = 1) and f = 10 / s, for 250 steps (about 1.2 s): emission only on the first step
// starting at or after each k / f (k >= 1), none in between; the alive filaments' centroids stay
// inside Cv; the per-step diagnostics match state.filaments; a filament moved out of Cv is
// removed (by removeFilamentsOutside directly, and by the advection stage of the next step).
// Second test: no node ever lies in the floor or in the cylinder (solid_constraint.h), and the
// alive nodes never exceed element_budget x the liquid in Cv, the oldest filaments going first.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/filament_wake_stages.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

constexpr double kFrequency = 10.0;

SceneConfig lowReynoldsCylinder() {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"emission_frequency", kFrequency}};
  return parseScene(doc, test::scenePath("cylinder_static_quick"));
}

Vec3 centroid(std::span<const Vec3> nodes) {
  Vec3 c{};
  for (const Vec3& p : nodes) c += p;
  return c / static_cast<double>(nodes.size());
}

TEST(FilamentScene, EmissionTimingRegionAndDiagnostics) {
  Simulation sim(lowReynoldsCylinder(), "filament", makeDefaultRegistry(), 1);
  SimulationState& s = sim.state();
  ASSERT_EQ(wakeState(s).parameters.critical_reynolds, 500.0);
  // Events k / f, k >= 1: the number of events at or before t (same 1e-9 tolerance as the code).
  auto eventsBy = [](double t) { return std::floor(t * kFrequency + 1e-9); };
  double events_seen = 0.0;
  int emitting_steps = 0, timing_errors = 0, region_errors = 0;
  std::string first_errors;
  for (int step = 0; step < 250; ++step) {
    const double t0 = s.time;
    sim.step();
    const WakeDiagnostics& d = wakeState(s).diagnostics;
    const bool event = eventsBy(t0) > events_seen;
    if (event) events_seen = eventsBy(t0);
    const bool emitted = d.elements_emitted > 0;
    emitting_steps += emitted ? 1 : 0;
    if (event != emitted || (event && d.separation_points == 0)) {
      ++timing_errors;
      if (timing_errors <= 5)
        first_errors += "step " + std::to_string(step) + " starting at t = " + std::to_string(t0) +
                        " s: event due " + (event ? "yes" : "no") + ", filaments emitted " +
                        std::to_string(d.elements_emitted) + "\n";
    }
    // 2 d0 = 0.125 m slabs across a 1 m cylinder would fit 9 filaments per event, but the
    // separation points at Re0 = 500 span two of the slabs here: measured 2 filaments at
    // every event of the 250 steps, so more than 2 means the slab picking changed.
    EXPECT_LE(d.elements_emitted, 2u) << "step " << step;
    ASSERT_EQ(d.filaments_alive, wakeState(s).filaments.filamentCount()) << "step " << step;
    ASSERT_EQ(d.filament_nodes, wakeState(s).filaments.nodeCount()) << "step " << step;
    double gamma = 0.0;
    for (const Filament& f : wakeState(s).filaments.filaments()) gamma += f.circulation;
    ASSERT_DOUBLE_EQ(d.total_circulation, gamma) << "step " << step;
    for (std::size_t f = 0; f < wakeState(s).filaments.filamentCount(); ++f)
      region_errors +=
          wakeState(s).region.contains(centroid(wakeState(s).filaments.nodes(f))) ? 0 : 1;
  }
  std::printf("t = %.3f s: %.0f events, %d emitting steps, %zu filaments alive (%zu nodes)\n",
              s.time, events_seen, emitting_steps, wakeState(s).filaments.filamentCount(),
              wakeState(s).filaments.nodeCount());
  EXPECT_EQ(timing_errors, 0) << first_errors;
  EXPECT_EQ(region_errors, 0);
  EXPECT_GE(events_seen, 10.0);
  ASSERT_GE(wakeState(s).filaments.filamentCount(), 2u);

  // removeFilamentsOutside on a copy: filament 0 moved 100 m downstream of Cv goes, the others
  // stay as they were.
  const Domain cv = wakeState(s).region;
  FilamentSet copy = wakeState(s).filaments;
  const Filament first = copy.filament(0);
  for (std::size_t k = first.first_node; k < first.first_node + first.node_count; ++k)
    copy.nodes()[k].x = cv.max.x + 100.0;
  EXPECT_EQ(removeFilamentsOutside(copy, cv), 1u);
  ASSERT_EQ(copy.filamentCount(), wakeState(s).filaments.filamentCount() - 1);
  for (std::size_t f = 0; f < copy.filamentCount(); ++f) {
    const auto a = copy.nodes(f), b = wakeState(s).filaments.nodes(f + 1);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "filament " << f + 1;
    EXPECT_EQ(copy.filament(f).circulation, wakeState(s).filaments.filament(f + 1).circulation);
  }

  // The same inside the simulation: the next step's advection removes it.
  for (std::size_t k = first.first_node; k < first.first_node + first.node_count; ++k)
    wakeState(s).filaments.nodes()[k].x = cv.max.x + 100.0;
  sim.step();
  for (const Vec3& p : wakeState(s).filaments.nodes()) ASSERT_LT(p.x, cv.max.x + 50.0);
}

// Steps the low-Re cylinder 250 times with the given element budget; checks the budget every
// step; returns the lowest node z, the smallest distance from the cylinder's axis (radius
// 0.5 m about x = 5, y = 4) of the nodes above its bottom cap, and the final node count and
// liquid in Cv.
struct BudgetRun {
  double lowest = 1e9, closest = 1e9;
  std::size_t nodes = 0, liquid_in_region = 0;
};

constexpr double kAboveCap = 0.1;  // m, above the bottom cap's samples (spacing 0.125 m)

BudgetRun runWithBudget(double budget) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {
      {"critical_reynolds", 500.0}, {"emission_frequency", kFrequency}, {"element_budget", budget}};
  Simulation sim(parseScene(doc, test::scenePath("cylinder_static_quick")), "filament",
                 makeDefaultRegistry(), 1);
  SimulationState& s = sim.state();
  BudgetRun r;
  for (int step = 0; step < 250; ++step) {
    sim.step();
    const WakeDiagnostics& d = wakeState(s).diagnostics;
    if (budget > 0.0) {
      EXPECT_LE(static_cast<double>(d.filament_nodes),
                budget * static_cast<double>(d.liquid_in_region))
          << "step " << step;
    }
    for (const Vec3& p : wakeState(s).filaments.nodes()) {
      r.lowest = std::min(r.lowest, p.z);
      // A section's bottom line lies on the cylinder's bottom cap (Fig. 3), which stands on the
      // floor: those nodes stay in that contact face. Above it none may be inside.
      if (p.z > kAboveCap) r.closest = std::min(r.closest, std::hypot(p.x - 5.0, p.y - 4.0));
    }
  }
  r.nodes = wakeState(s).filaments.nodeCount();
  r.liquid_in_region = wakeState(s).diagnostics.liquid_in_region;
  return r;
}

TEST(FilamentScene, VerticesStayOutOfSolidsAndWithinTheElementBudget) {
  // 0.05 nodes per liquid particle in Cv (a few hundred nodes) binds within the 1.2 s; 0 = none.
  constexpr double kBudget = 0.05;
  const BudgetRun bounded = runWithBudget(kBudget), free = runWithBudget(0.0);
  std::printf(
      "budget %.2f: %zu nodes (bound %.0f); unbounded: %zu nodes; lowest vertex z = "
      "%.4f / %.4f m, closest to the cylinder axis %.4f / %.4f m\n",
      kBudget, bounded.nodes, kBudget * static_cast<double>(bounded.liquid_in_region), free.nodes,
      bounded.lowest, free.lowest, bounded.closest, free.closest);
  EXPECT_GT(static_cast<double>(free.nodes),
            kBudget * static_cast<double>(bounded.liquid_in_region));  // the bound did bind
  EXPECT_GT(bounded.nodes, 0u);
  // A node put back onto a sample's tangent plane (samples 0.125 m apart) lies inside the true
  // circle by at most about the sagitta of half a spacing, (0.0625)^2 / (2 R) = 4 mm. Before the
  // constraint, nodes sank into the floor and refinement put nodes on chords 6 cm inside.
  for (const BudgetRun& r : {bounded, free}) {
    EXPECT_GE(r.lowest, 0.0);
    EXPECT_GE(r.closest, 0.5 - 0.005);
  }
}

}  // namespace
}  // namespace wake
