// Flow past obstacles: the open channel reaches a steady state, and no liquid particle ever ends
// inside an obstacle, static (cylinder, bunny) or towed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// Runs `scene` to `end` s, checking the inside count every `every` steps.
void expectNoLiquidInside(Simulation& sim, double end, int every = 10) {
  while (sim.state().time < end) {
    sim.step();
    if (sim.state().step % every == 0) {
      ASSERT_EQ(sim.liquidInsideObstacles(), 0u) << "step " << sim.state().step;
    }
  }
}

TEST(ObstacleScenes, ChannelReachesSteadyStateAroundTheCylinder) {
  SceneConfig scene = loadSceneFile(test::scenePath("cylinder_static_quick"));
  const double v0 = scene.channel->speed;
  const double upstream_begin = scene.tank.min.x + scene.channel->buffer_length;
  const double upstream_end =
      scene.obstacles[0].placement.translation.x - 2 * scene.obstacles[0].radius;
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  const auto n0 = static_cast<double>(sim.state().liquid.size());
  double min_count = 1e300, max_count = 0, speed_sum = 0;
  int samples = 0;
  const LiquidParticles& f = sim.state().liquid;
  while (sim.state().time < scene.end_time) {
    sim.step();
    if (sim.state().step % 10 != 0) continue;
    ASSERT_EQ(sim.liquidInsideObstacles(), 0u) << "step " << sim.state().step;
    if (sim.state().time < 0.5 * scene.end_time) continue;
    const auto n = static_cast<double>(f.size());
    min_count = std::min(min_count, n), max_count = std::max(max_count, n);
    double vx = 0, m = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.position[i].x > upstream_begin && f.position[i].x < upstream_end)
        vx += f.velocity[i].x, m += 1;
    speed_sum += vx / m;
    ++samples;
  }
  ASSERT_GT(samples, 10);
  const double mean_speed = speed_sum / samples;
  std::printf("liquid count %g .. %g (start %g); upstream mean u = %.4f m/s (v0 = %g)\n", min_count,
              max_count, n0, mean_speed, v0);
  EXPECT_NEAR(min_count / n0, 1.0, 0.05);
  EXPECT_NEAR(max_count / n0, 1.0, 0.05);
  EXPECT_NEAR(mean_speed / v0, 1.0, 0.10);
}

TEST(ObstacleScenes, NoLiquidEntersTheBunny) {
  SceneConfig scene = loadSceneFile(test::scenePath("bunny_quick"));
  if (!std::filesystem::exists(scene.obstacles[0].mesh_file)) GTEST_SKIP() << "bunny mesh missing";
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  expectNoLiquidInside(sim, 2.0);
}

TEST(ObstacleScenes, TowedCylinderMovesOnItsPathAndKeepsLiquidOut) {
  SceneConfig scene = loadSceneFile(test::scenePath("cylinder_moving_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  ASSERT_EQ(sim.state().moving_bodies.size(), 1u);
  const MovingBody& body = sim.state().moving_bodies[0];
  const Vec3 v = body.path.velocity(0.0);
  expectNoLiquidInside(sim, 2.0);
  // The boundary sits where the step that last moved it put it: reference + v t, t = start of
  // that step; every particle carries the body's velocity (used by the friction term).
  const double t_moved = sim.state().time - sim.state().dt;
  const BoundaryParticles& b = sim.state().boundary;
  for (std::size_t k = 0; k < body.count; ++k) {
    const Vec3 expect = body.reference[k] + v * t_moved;
    ASSERT_NEAR(b.position[body.first + k].x, expect.x, 1e-9);
    ASSERT_EQ(b.velocity[body.first + k], v);
  }
  EXPECT_TRUE(sim.pipeline().has("obstacle motion"));
}

TEST(ObstacleScenes, StaticScenesHaveNoMotionStageAndChannelsHaveTheirs) {
  Simulation tank(loadSceneFile(test::scenePath("dam_break_quick")), "wcsph", makeDefaultRegistry(),
                  1);
  EXPECT_FALSE(tank.pipeline().has("obstacle motion"));
  EXPECT_FALSE(tank.pipeline().has("channel buffers"));
  Simulation channel(loadSceneFile(test::scenePath("cylinder_static_quick")), "wcsph",
                     makeDefaultRegistry(), 1);
  EXPECT_FALSE(channel.pipeline().has("obstacle motion"));
  EXPECT_TRUE(channel.pipeline().has("channel buffers"));
  EXPECT_TRUE(channel.pipeline().has("inflow and outflow"));
}

}  // namespace
}  // namespace wake
