// Separation points (Eq. 4) on the cylinder_static_quick channel after 1 s of flow: with Re0 = 0
// every wetted cylinder particle, with Re0 = 1e12 none. The histogram of the angle from the front
// stagnation point is printed for several Re0 (the paper's 2500 included; with L = 1 m, mu = 1 and
// v0 = 1.5 m/s, Re peaks near 1,700 at the shoulders, so 2500 selects nothing here). Eq. 4 is a
// speed criterion: its points gather where the slip velocity peaks, around 90 degrees, which is
// where real flows at subcritical Re separate (80-90 degrees). Checked at Re0 = 1500: points
// exist, none within 20 degrees of the front stagnation point, mean angle 70-120 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "variants/variant_registry.h"
#include "vortex/separation_detection.h"

namespace wake {
namespace {

// The obstacle particles' liquid neighbours read off the liquid's boundary lists (the pipeline's
// fast path) are the pairs a fresh grid query finds; Re_i agrees to round-off.
TEST(SeparationOnCylinder, TransposedBoundaryListsGiveTheQueriedPairs) {
  const SceneConfig scene = loadSceneFile(test::scenePath("cylinder_static_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  while (sim.state().time < 0.5) sim.step();
  SimulationState& s = sim.state();
  s.liquid_grid.build(s.liquid.position);
  s.boundary_grid.query(s.liquid.position, s.boundary_neighbours);
  SeparationResult queried, transposed;
  detectSeparation(s, 500.0, queried, false);
  detectSeparation(s, 500.0, transposed, true);
  ASSERT_EQ(queried.neighbours.queryCount(), transposed.neighbours.queryCount());
  std::size_t pairs = 0;
  for (std::size_t q = 0; q < queried.neighbours.queryCount(); ++q) {
    const auto a = queried.neighbours.of(q), b = transposed.neighbours.of(q);
    std::vector<std::uint32_t> sa(a.begin(), a.end()), sb(b.begin(), b.end());
    std::sort(sa.begin(), sa.end());
    ASSERT_EQ(sa, sb) << "obstacle particle " << q;
    pairs += sa.size();
  }
  EXPECT_GT(pairs, 1000u);
  EXPECT_EQ(queried.liquid_count, transposed.liquid_count);
  for (std::size_t k = 0; k < queried.reynolds.size(); ++k)
    EXPECT_NEAR(transposed.reynolds[k], queried.reynolds[k], 1e-12 * (1.0 + queried.reynolds[k]));
  EXPECT_FALSE(queried.points.empty());
  // A state whose boundary lists are missing falls back to the query.
  s.boundary_neighbours = NeighbourLists{};
  SeparationResult fallback;
  detectSeparation(s, 500.0, fallback, true);
  EXPECT_EQ(fallback.liquid_count, queried.liquid_count);
}

// A scene without obstacles (only tank walls): the fast path has nothing to transpose.
TEST(SeparationOnCylinder, TransposedPathWithoutObstacles) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["time"]["relaxation_time"] = 0.0;  // one step of the lattice is all this needs
  Simulation sim(parseScene(doc, "<tank>"), "wcsph", makeDefaultRegistry(), 1);
  sim.step();
  SimulationState& s = sim.state();
  s.liquid_grid.build(s.liquid.position);
  s.boundary_grid.query(s.liquid.position, s.boundary_neighbours);
  SeparationResult r;
  detectSeparation(s, 0.0, r, true);
  EXPECT_TRUE(r.points.empty());
  EXPECT_EQ(r.neighbours.queryCount(), 0u);
}

TEST(SeparationOnCylinder, AngleHistogramAfterOneSecond) {
  const SceneConfig scene = loadSceneFile(test::scenePath("cylinder_static_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  while (sim.state().time < 1.0) sim.step();
  // The grid of the last step is over the liquid before integration: rebuild it over the current
  // positions (what a stage between the force stages and integration would see).
  SimulationState& s = sim.state();
  s.liquid_grid.build(s.liquid.position);
  const BoundaryParticles& b = s.boundary;
  const Vec3 centre = scene.obstacles.at(0).placement.translation;
  const Vec3 upstream = -scene.flow_velocity / norm(scene.flow_velocity);

  SeparationResult r;
  std::size_t wetted = 0, cylinder = 0;
  detectSeparation(s, 0.0, r);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.body[k] == 0) continue;
    ++cylinder;
    if (r.liquid_count[k] > 0) ++wetted;
  }
  EXPECT_GT(wetted, 0u);
  EXPECT_LT(wetted, cylinder);  // the cylinder stands out of the water
  EXPECT_EQ(r.points.size(), wetted);
  detectSeparation(s, 1e12, r);
  EXPECT_TRUE(r.points.empty());

  constexpr int kBins = 18;  // 10 degrees each, 0 = front stagnation point, 180 = rear
  auto angleOf = [&](std::size_t k) {
    Vec3 d = b.position[k] - centre;
    d.z = 0.0;
    return std::acos(std::clamp(dot(d, upstream) / norm(d), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  };
  auto binOf = [&](double angle) { return std::min(kBins - 1, static_cast<int>(angle / 10.0)); };
  std::array<int, kBins> wet{};
  std::array<double, kBins> re_sum{};
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.body[k] != 0 && r.liquid_count[k] > 0) {
      ++wet[binOf(angleOf(k))];
      re_sum[binOf(angleOf(k))] += r.reynolds[k];
    }
  const std::array<double, 4> re0s = {2500.0, 1600.0, 1500.0, 1000.0};  // 2500: the paper's
  std::array<std::array<int, kBins>, re0s.size()> hist{};
  std::array<std::size_t, re0s.size()> total{};
  double mean_angle_1500 = 0.0;
  for (std::size_t c = 0; c < re0s.size(); ++c) {
    detectSeparation(s, re0s[c], r);
    total[c] = r.points.size();
    for (std::uint32_t k : r.points) {
      ++hist[c][binOf(angleOf(k))];
      if (re0s[c] == 1500.0) mean_angle_1500 += angleOf(k) / static_cast<double>(r.points.size());
    }
  }
  std::printf(
      "t = %.3f s, %zu wetted of %zu cylinder particles; separation points per bin of the "
      "angle from the front stagnation point\n",
      s.time, wetted, cylinder);
  std::printf("  angle   | wetted | mean Re | Re0 = 2500 | 1600 | 1500 | 1000\n");
  for (int i = 0; i < kBins; ++i)
    std::printf("%3d-%3d   | %6d | %7.0f | %10d | %4d | %4d | %4d\n", 10 * i, 10 * i + 10, wet[i],
                wet[i] ? re_sum[i] / wet[i] : 0.0, hist[0][i], hist[1][i], hist[2][i], hist[3][i]);
  std::printf(
      "totals    |        |         | %10zu | %4zu | %4zu | %4zu; mean angle at Re0 = 1500: "
      "%.1f deg\n",
      total[0], total[1], total[2], total[3], mean_angle_1500);
  ASSERT_GT(total[2], 0u);
  EXPECT_EQ(hist[2][0] + hist[2][1], 0) << "no separation at the front stagnation point";
  EXPECT_GT(mean_angle_1500, 70.0);
  EXPECT_LT(mean_angle_1500, 120.0);
}

}  // namespace
}  // namespace wake
