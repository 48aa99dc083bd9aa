// The Barnes-Hut tree (wake.opening_angle, vortex/vortex_tree.h) on real wake states: the quick
// cylinder channel (Re0 = 500, emission from t = 0.2 s) after 300 steps of the filament and the
// vortex particle variants, u' at the liquid in Cv by the tree against the direct sum (relative L2
// and largest error over the largest |u'|, measured values printed), and the scene key reaching
// the pipeline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../runner/scene_paths.h"
#include "core/induced_velocity.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/filament_wake_stages.h"
#include "synthesis/wake_parameters.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"
#include "vortex/biot_savart.h"
#include "vortex/vortex_particle_dynamics.h"

namespace wake {
namespace {

struct Errors {
  double relative_l2, max_over_max;
};

Errors compare(const std::vector<Vec3>& approx, const std::vector<Vec3>& exact) {
  double num = 0, den = 0, worst = 0, largest = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    num += squaredNorm(approx[i] - exact[i]);
    den += squaredNorm(exact[i]);
    worst = std::max(worst, norm(approx[i] - exact[i]));
    largest = std::max(largest, norm(exact[i]));
  }
  return {std::sqrt(num / den), worst / largest};
}

SceneConfig quickCylinder(double opening_angle) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"opening_angle", opening_angle}};
  return parseScene(doc, "tree.json");
}

std::vector<Vec3> liquidInRegion(const SimulationState& s) {
  std::vector<Vec3> points;
  for (const Vec3& x : s.liquid.position)
    if (wakeState(s).region.contains(x)) points.push_back(x);
  return points;
}

TEST(TreeSummationOnWake, FilamentFieldAgreesWithDirectSum) {
  Simulation sim(quickCylinder(0.0), "filament", makeDefaultRegistry(), 2);
  for (int step = 0; step < 300; ++step) sim.step();
  const SimulationState& s = sim.state();
  ASSERT_GT(wakeState(s).filaments.filamentCount(), 5u);
  const std::vector<Vec3> points = liquidInRegion(s);
  std::vector<Vec3> direct(points.size());
  inducedVelocity(wakeState(s).filaments, points, direct);
  for (const auto& [theta, bound] :
       std::vector<std::pair<double, double>>{{0.3, 2e-3}, {0.5, 1e-2}, {0.7, 3e-2}}) {
    std::vector<Vec3> tree(points.size());
    inducedVelocity(wakeState(s).filaments, points, tree, {BiotSavartMethod::kMidpoint, 0, theta});
    const Errors e = compare(tree, direct);
    std::printf(
        "filaments %zu, segments %zu, points %zu, theta %.1f: relative L2 %.2e, max/max %.2e\n",
        wakeState(s).filaments.filamentCount(), wakeState(s).filaments.enabledSegmentCount(),
        points.size(), theta, e.relative_l2, e.max_over_max);
    EXPECT_LT(e.relative_l2, bound) << "theta " << theta;
    EXPECT_LT(e.max_over_max, 3.0 * bound) << "theta " << theta;
  }
}

TEST(TreeSummationOnWake, VortexParticleFieldAgreesWithDirectSum) {
  Simulation sim(quickCylinder(0.0), "vortex_particle", makeDefaultRegistry(), 2);
  for (int step = 0; step < 300; ++step) sim.step();
  const SimulationState& s = sim.state();
  ASSERT_GT(wakeState(s).vortex_particles.size(), 50u);
  const std::vector<Vec3> points = liquidInRegion(s);
  std::vector<Vec3> direct(points.size()), tree(points.size());
  blobInducedVelocity(wakeState(s).vortex_particles, points, wakeState(s).parameters.core_radius,
                      direct, 0, 0.0);
  blobInducedVelocity(wakeState(s).vortex_particles, points, wakeState(s).parameters.core_radius,
                      tree, 0, 0.5);
  const Errors e = compare(tree, direct);
  std::printf("vortex particles %zu, points %zu, theta 0.5: relative L2 %.2e, max/max %.2e\n",
              wakeState(s).vortex_particles.size(), points.size(), e.relative_l2, e.max_over_max);
  EXPECT_LT(e.relative_l2, 1e-2);
}

// The scene key reaches the pipeline: the wake synthesis stage of a state loaded with
// opening_angle 0.5 gives the liquid in Cv exactly the tree's field (same points, same order),
// which differs from the direct one.
TEST(TreeSummationOnWake, SceneKeySelectsTheTree) {
  const SceneConfig scene = quickCylinder(0.5);
  EXPECT_EQ(scene.section<WakeParameters>().opening_angle, 0.5);
  EXPECT_EQ(scene.resolved["wake"]["opening_angle"], 0.5);
  Simulation sim(scene, "filament", makeDefaultRegistry(), 2);
  SimulationState& s = sim.state();
  for (int step = 0; step < 140; ++step) sim.step();
  ASSERT_GT(wakeState(s).filaments.filamentCount(), 0u);
  wakeState(s).next_emission_time =
      1e9;  // no emission in the stage run below: the filaments stay as they are
  const WakeStages stages = makeFilamentWakeStages();
  stages.synthesis.run(s);
  std::vector<Vec3> points, carried;
  for (std::size_t i = 0; i < s.liquid.size(); ++i)
    if (wakeState(s).region.contains(s.liquid.position[i])) {
      points.push_back(s.liquid.position[i]);
      carried.push_back(s.liquid.field(kInducedVelocity)[i]);
    }
  ASSERT_GT(points.size(), 100u);
  std::vector<Vec3> tree(points.size()), direct(points.size());
  inducedVelocity(wakeState(s).filaments, points, tree, {BiotSavartMethod::kMidpoint, 0, 0.5});
  inducedVelocity(wakeState(s).filaments, points, direct);
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_EQ(carried[k].x, tree[k].x) << k;
    ASSERT_EQ(carried[k].y, tree[k].y) << k;
    ASSERT_EQ(carried[k].z, tree[k].z) << k;
  }
  EXPECT_GT(compare(carried, direct).relative_l2, 1e-6);
}

}  // namespace
}  // namespace wake
