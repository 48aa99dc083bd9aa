// WCSPH at the edges of its validity: each case either runs stably for its steps or stops with a
// diagnostic that names the cause; none may leave a NaN in the state it reports. The expected
// outcome of every case is listed in the extremes table in docs/robustness.md.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/fault_check.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "sph/time_step_control.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// A small closed dam break (1,920 liquid particles, h = 0.05 m, c = 35 m/s), the base of most
// cases: small enough that hundreds of steps take a second or two.
nlohmann::json smallDamBreak() {
  nlohmann::json doc = test::sceneDocument("dam_break_quick");
  doc["tank"]["max"] = {0.8, 0.3, 0.5};
  doc["liquid_blocks"][0]["max"] = {0.25, 0.3, 0.4};
  return doc;
}

struct Outcome {
  std::int64_t steps = 0;  // steps completed
  bool stopped = false;    // a fault or time-step violation was raised
  std::string message;     // its diagnostic
};

bool stateIsFinite(const SimulationState& s) {
  for (std::size_t i = 0; i < s.liquid.size(); ++i)
    if (!isFinite(s.liquid.position[i]) || !isFinite(s.liquid.velocity[i]) ||
        !std::isfinite(s.liquid.density[i]) || !std::isfinite(s.liquid.pressure[i]))
      return false;
  return true;
}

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
    EXPECT_TRUE(stateIsFinite(sim.state())) << "NaN/Inf after step " << o.steps;
  }
  return o;
}

Outcome run(const nlohmann::json& doc, int steps) {
  Simulation sim(parseScene(doc, "extreme.json"), "wcsph", makeDefaultRegistry(), 2);
  return run(sim, steps);
}

double cflBound(const nlohmann::json& doc) {
  const SceneConfig s = parseScene(doc, "extreme.json");
  return s.time_step.cfl * s.sph.support_radius / s.sph.speed_of_sound;
}

// The CFL bound lambda h / (c + v_max) at the surge's speed scale v = 2 sqrt(g H), H the
// column's height (0.4 m: 3.96 m/s; measured v_max 3.98 m/s at step 599): a fixed step at 0.9
// of it stays inside the live bound unless the liquid passes 8 m/s. (At 0.9 lambda h / c, the
// bound at rest, the splash at the scene's alpha 0.02 crossed it at step 599.)
double surgeCflBound(const nlohmann::json& doc) {
  const SceneConfig s = parseScene(doc, "extreme.json");
  const LiquidBlock& column = s.liquid_blocks.front();
  const double surge = 2.0 * std::sqrt(norm(s.sph.gravity) * (column.max.z - column.min.z));
  return s.time_step.cfl * s.sph.support_radius / (s.sph.speed_of_sound + surge);
}

TEST(Extremes, FixedStepAtNineTenthsOfTheCflBoundStaysStable) {
  nlohmann::json doc = smallDamBreak();
  const double dt = 0.9 * surgeCflBound(doc);
  doc["time"]["mode"] = "fixed";
  doc["time"]["dt"] = dt;
  Simulation sim(parseScene(doc, "extreme.json"), "wcsph", makeDefaultRegistry(), 2);
  const Outcome o = run(sim, 600);  // 0.31 s: the column has collapsed and hit the far wall
  EXPECT_FALSE(o.stopped) << o.message;
  EXPECT_EQ(o.steps, 600);
  EXPECT_LT(sim.state().stats.max_density_ratio, 1.1);
}

TEST(Extremes, FixedStepAtTwiceTheCflBoundIsRefusedAtTheFirstStep) {
  nlohmann::json doc = smallDamBreak();
  doc["time"]["mode"] = "fixed";
  doc["time"]["dt"] = 2.0 * cflBound(doc);
  const Outcome o = run(doc, 10);
  EXPECT_TRUE(o.stopped);
  EXPECT_EQ(o.steps, 0);
  EXPECT_NE(o.message.find("exceeds the CFL bound"), std::string::npos) << o.message;
}

TEST(Extremes, SingleLiquidParticleSettlesOnTheFloor) {
  nlohmann::json doc = smallDamBreak();
  const double s = doc["discretisation"]["spacing"];
  // One lattice cell at mid-height: a single particle at (s/2, s/2, 0.2125).
  doc["liquid_blocks"][0] = {{"min", {0.0, 0.0, 0.2}}, {"max", {s, s, 0.2 + s}}};
  // One thread: a parallel loop over one particle is all fork-join overhead.
  Simulation sim(parseScene(doc, "extreme.json"), "wcsph", makeDefaultRegistry(), 1);
  ASSERT_EQ(sim.state().liquid.size(), 1u);
  // 5,000 steps (2.8 s): at the scene's boundary alpha 0.02 it bounces on the floor until about
  // 4,000 steps (|v| 0.052 m/s at 3,000, 0.006 at 4,000, 3e-4 at 5,000; 0.05 damped it by 3,000).
  const Outcome o = run(sim, 5000);
  EXPECT_FALSE(o.stopped) << o.message;
  const Vec3 x = sim.state().liquid.position[0];
  // It fell (free fall takes 0.2 s) and came to rest. Alone, its own density is only
  // m W(0) = 0.32 rho0, and pressure (clamped at 0) starts only at rho0, so it sinks into the
  // wall's support until the wall supplies the rest: measured 0.23 spacing below the inner face,
  // still above the first wall layer (at -s/2), with rho = 1.0003 rho0.
  EXPECT_GT(sim.state().time, 0.3);
  EXPECT_LT(x.z, 0.0);
  EXPECT_GT(x.z, -0.5 * s);
  EXPECT_LT(norm(sim.state().liquid.velocity[0]), 0.05);
  EXPECT_NEAR(sim.state().liquid.density[0], 1000.0, 5.0);
}

TEST(Extremes, CoincidentParticlesStayFinite) {
  nlohmann::json doc = smallDamBreak();
  Simulation sim(parseScene(doc, "extreme.json"), "wcsph", makeDefaultRegistry(), 2);
  LiquidParticles& f = sim.state().liquid;
  // Two interior particles put on one position: r = 0 between them, so the kernel gradient's
  // division by r and the viscosity's 1 / r^2 are exercised.
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 x = f.position[i];
    if (std::abs(x.x - 0.1125) < 1e-9 && std::abs(x.y - 0.1375) < 1e-9) {
      if (std::abs(x.z - 0.1875) < 1e-9) a = i;
      if (std::abs(x.z - 0.2125) < 1e-9) b = i;
    }
  }
  ASSERT_NE(a, b);
  f.position[b] = f.position[a];
  const std::uint32_t id_a = f.id[a], id_b = f.id[b];
  const Outcome o = run(sim, 200);
  EXPECT_FALSE(o.stopped) << o.message;
  EXPECT_EQ(o.steps, 200);
  Vec3 xa, xb;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.id[i] == id_a) xa = f.position[i];
    if (f.id[i] == id_b) xb = f.position[i];
  }
  // Same position, same neighbours, zero mutual pressure force (x_ij = 0): the pair moves as one
  // particle of twice the mass, bit for bit, and the liquid around it stays calm.
  EXPECT_EQ(norm(xa - xb), 0.0);
  EXPECT_LT(sim.state().stats.max_density_ratio, 1.05);
}

TEST(Extremes, ObstacleFasterThanSoundStopsWithASpeedBlowUp) {
  nlohmann::json doc = test::sceneDocument("cylinder_moving_quick");
  const double c = doc["fluid"]["speed_of_sound"];
  doc["obstacles"][0]["motion"]["velocity"] = {2.0 * c, 0.0, 0.0};
  doc["time"]["end_time"] = 0.1;  // x = 3 + 8 m: the scene check keeps it out of the far wall
  const Outcome o = run(doc, 400);
  ASSERT_TRUE(o.stopped) << "ran " << o.steps << " steps";
  // Measured: step 2, liquid pushed ahead of the cylinder at 43 m/s > c = 40 m/s.
  EXPECT_LE(o.steps, 10);
  EXPECT_NE(o.message.find("speed blow-up"), std::string::npos) << o.message;
}

TEST(Extremes, TenfoldGravityOnStillWaterRunsStably) {
  nlohmann::json doc = smallDamBreak();
  doc["fluid"]["gravity"] = {0.0, 0.0, -98.1};
  doc["tank"]["max"] = {0.4, 0.3, 0.5};
  doc["liquid_blocks"][0]["max"] = {0.4, 0.3, 0.4};
  doc["liquid_blocks"][0]["hydrostatic"] = true;
  // rho0 g H = 3.9e4 Pa against Tait's B = rho0 c^2 / 7 = 1.75e5 Pa: rho / rho0 = 1.03 at the
  // bottom. The still column must stay still.
  Simulation sim(parseScene(doc, "extreme.json"), "wcsph", makeDefaultRegistry(), 2);
  const Outcome o = run(sim, 300);
  EXPECT_FALSE(o.stopped) << o.message;
  EXPECT_LT(sim.state().stats.max_density_ratio, 1.05);
  EXPECT_LT(sim.state().stats.max_speed, 0.1 * 35.0);
}

// At 100 g the falling liquid reaches sqrt(2 g H) = 28 m/s and splashes beyond c = 35 m/s:
// WCSPH's premise (Mach << 1) fails, and the fault check stops the run instead of going on.
TEST(Extremes, HundredfoldGravityStopsWithASpeedBlowUp) {
  nlohmann::json doc = smallDamBreak();
  doc["fluid"]["gravity"] = {0.0, 0.0, -981.0};
  const Outcome o = run(doc, 2000);
  ASSERT_TRUE(o.stopped) << "ran " << o.steps << " steps";
  EXPECT_NE(o.message.find("speed blow-up"), std::string::npos) << o.message;
}

// 10^4 g: one force-bounded step already accelerates the bottom layer to c.
TEST(Extremes, TenThousandfoldGravityStopsAtOnceWithASpeedBlowUp) {
  nlohmann::json doc = smallDamBreak();
  doc["fluid"]["gravity"] = {0.0, 0.0, -98100.0};
  const Outcome o = run(doc, 100);
  ASSERT_TRUE(o.stopped) << "ran " << o.steps << " steps";
  EXPECT_LE(o.steps, 5);
  EXPECT_NE(o.message.find("speed blow-up"), std::string::npos) << o.message;
}

}  // namespace
}  // namespace wake
