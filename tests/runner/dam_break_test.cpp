// The dam break runs to its end with no liquid particle escaping the tank, conserves mass
// exactly through Z-order re-sorting, and gives bit-identical results for 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <numeric>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

double totalMass(const LiquidParticles& f) {
  return std::accumulate(f.mass.begin(), f.mass.end(), 0.0);
}

TEST(DamBreak, RunsToItsEndWithoutAParticleEscaping) {
  SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  const LiquidParticles& f = sim.state().liquid;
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

// Each particle's pair sums run in one thread in a fixed order, in either precision
// (discretisation.precision), so the thread count does not change a bit.
void expectIdenticalForOneAndTwoThreads(const char* precision) {
  nlohmann::json doc = test::sceneDocument("dam_break_quick");
  doc["discretisation"]["precision"] = precision;
  const SceneConfig scene = parseScene(doc, test::scenePath("dam_break_quick"));
  Simulation one(scene, "wcsph", makeDefaultRegistry(), 1);
  for (int k = 0; k < 60; ++k) one.step();
  Simulation two(scene, "wcsph", makeDefaultRegistry(), 2);
  for (int k = 0; k < 60; ++k) two.step();
  const LiquidParticles &a = one.state().liquid, &b = two.state().liquid;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.position[i], b.position[i]) << precision << ", slot " << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << precision << ", slot " << i;
  }
  EXPECT_EQ(one.state().time, two.state().time);
}

TEST(DamBreak, ResultsAreIdenticalForOneAndTwoThreads) {
  expectIdenticalForOneAndTwoThreads("double");
  expectIdenticalForOneAndTwoThreads("float");
}

// The surge front: the mean x of the 20 liquid particles furthest along the tank (m).
double front(const LiquidParticles& f) {
  std::vector<double> x;
  for (const Vec3& p : f.position) x.push_back(p.x);
  std::partial_sort(x.begin(), x.begin() + 20, x.end(), std::greater<>());
  return std::accumulate(x.begin(), x.begin() + 20, 0.0) / 20.0;
}

// Steps `sim` past time t and returns its front at t exactly, linear between the steps on either
// side: two runs' adaptive steps do not land on the same times (a step moves the surge ~1.5 mm).
double frontAt(Simulation& sim, double t) {
  double t0 = sim.state().time, f0 = front(sim.state().liquid);
  while (sim.state().time < t) {
    t0 = sim.state().time, f0 = front(sim.state().liquid);
    sim.step();
  }
  const double t1 = sim.state().time, f1 = front(sim.state().liquid);
  return t1 > t0 ? f0 + (f1 - f0) * (t - t0) / (t1 - t0) : f1;
}

// discretisation.precision "float" against the double run of the same scene: the surge front
// stays within a quarter of a spacing of the double run's over the first 0.4 s (it runs
// 0.51 -> 1.46 m), at every 0.05 s, while single particles part: float round-off, like any
// perturbation of a splashing flow, grows. Measured: front difference at most
// 2.15 mm (0.09 spacings; 0.2 mm up to 0.3 s), largest particle separation 0.14 m at 0.4 s.
// One thread: CTest runs two tests at once on two cores (results do not depend on the count).
TEST(DamBreak, FloatPairLoopsKeepTheDoubleRunsFront) {
  nlohmann::json doc = test::sceneDocument("dam_break_quick");
  const SceneConfig dbl = parseScene(doc, test::scenePath("dam_break_quick"));
  doc["discretisation"]["precision"] = "float";
  const SceneConfig flt = parseScene(doc, test::scenePath("dam_break_quick"));
  Simulation a(dbl, "wcsph", makeDefaultRegistry(), 1);
  Simulation b(flt, "wcsph", makeDefaultRegistry(), 1);
  double worst = 0.0, last_front = 0.0;
  for (int k = 1; k <= 8; ++k) {
    const double t = 0.05 * k;
    const double fa = frontAt(a, t), fb = frontAt(b, t);
    std::printf("t %.2f s: front %.4f m (double), %.4f m (float)\n", t, fa, fb);
    worst = std::max(worst, std::abs(fa - fb));
    last_front = fa;
  }
  std::vector<Vec3> by_id(a.state().liquid.size());
  for (std::size_t i = 0; i < by_id.size(); ++i)
    by_id[a.state().liquid.id[i]] = a.state().liquid.position[i];
  double separation = 0.0;
  for (std::size_t i = 0; i < by_id.size(); ++i)
    separation =
        std::max(separation, norm(b.state().liquid.position[i] - by_id[b.state().liquid.id[i]]));
  std::printf("front difference at most %.4g m; largest separation %.4g m\n", worst, separation);
  RecordProperty("front_difference", std::to_string(worst));
  RecordProperty("separation", std::to_string(separation));
  EXPECT_GT(last_front, 1.0);  // the surge has travelled
  EXPECT_LT(worst, 0.25 * dbl.sph.spacing);
  EXPECT_GT(separation, 1e-6);  // the float run is not the double run
}

}  // namespace
}  // namespace wake
