// The dam break runs to its end with no liquid particle escaping the tank, conserves mass
// exactly through Z-order re-sorting, and gives bit-identical results for 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "runner/scene_config.h"
#include "runner/simulation.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

double totalMass(const FluidParticles& f) {
  return std::accumulate(f.mass.begin(), f.mass.end(), 0.0);
}

TEST(DamBreak, RunsToItsEndWithoutAParticleEscaping) {
  SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  const FluidParticles& f = sim.state().fluid;
  const std::size_t n0 = f.size();
  const double m0 = totalMass(f);
  const Tank tank = sim.scene().tank;
  const double wall = tank.wall_layers * scene.sph.spacing;
  double front = 0.0;
  while (sim.state().time < scene.end_time) {
    ASSERT_NO_THROW(sim.step()) << "step " << sim.state().step;
    for (const Vec3& x : f.position) {
      ASSERT_GE(x.x, tank.min.x - wall);
      ASSERT_LE(x.x, tank.max.x + wall);
      ASSERT_GE(x.y, tank.min.y - wall);
      ASSERT_LE(x.y, tank.max.y + wall);
      ASSERT_GE(x.z, tank.min.z - wall);
      front = std::max(front, x.x);
    }
  }
  EXPECT_EQ(f.size(), n0);
  EXPECT_EQ(totalMass(f), m0);  // exact: masses are only permuted, never changed
  std::vector<std::uint32_t> ids(f.id.begin(), f.id.end());
  std::sort(ids.begin(), ids.end());
  for (std::uint32_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], k);
  // The surge reaches the far wall (1.6 m) well within 1.5 s: ~2 sqrt(g H) = 4.4 m/s.
  EXPECT_GT(front, tank.max.x - 0.1);
}

TEST(DamBreak, ResultsAreIdenticalForOneAndTwoThreads) {
  SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  Simulation one(scene, "wcsph", makeDefaultRegistry(), 1);
  for (int k = 0; k < 60; ++k) one.step();
  Simulation two(scene, "wcsph", makeDefaultRegistry(), 2);
  for (int k = 0; k < 60; ++k) two.step();
  const FluidParticles &a = one.state().fluid, &b = two.state().fluid;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.position[i], b.position[i]) << "slot " << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "slot " << i;
  }
  EXPECT_EQ(one.state().time, two.state().time);
}

}  // namespace
}  // namespace wake
