// A droplet without gravity through the real pipeline (variant wcsph_st), built from a scene
// document with every tank face open (no walls at all) and cut to a lattice ball.
//
// Laplace jump: the mean pressure of the particles deeper than h, averaged over the settled
// second half of the run, against the exact 2 sigma / R (R from the liquid volume, N m / rho0),
// within 15 %. Outside is vacuum at p = 0, and negative pressure stays clamped (the default): the
// surface particles, short of neighbours, read p = 0, which is the free-surface condition, and
// no background pressure is needed because no particle ever has to pull. Printed alongside,
// unchecked: Eq. 14 literally (delta_scale 1), Eq. 13's normalised curvature, and the checked
// case unclamped (measured 0.53, 0.80 and 1.085 against 1.077 clamped: the surface particles'
// tension adds under 1 %).
//
// Stability: 10,000 steps of a water droplet (sigma 0.0728 N/m, the default settings, c = 2 m/s,
// alpha = 0.05); no fault, all particles stay within 1.5 R of the centre, the kinetic energy
// stays below the surface energy sigma 4 pi R^2 of the ball (the only energy there is to convert)
// and, over the last 2,000 steps, below 1e-3 of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

constexpr double kSpacing = 0.01, kH = 0.02;

nlohmann::json dropletScene(double sigma, double sound, double alpha, const char* curvature,
                            double delta_scale = 2.0, bool clamp = true) {
  return {{"name", "droplet"},
          {"fluid",
           {{"gravity", {0.0, 0.0, 0.0}},
            {"speed_of_sound", sound},
            {"viscosity_alpha", alpha},
            {"clamp_negative_pressure", clamp}}},
          {"discretisation", {{"support_radius", kH}, {"spacing", kSpacing}}},
          {"time", {{"mode", "adaptive"}, {"cfl", 0.4}, {"max_dt", 0.01}}},
          {"tank",
           {{"min", {-0.3, -0.3, -0.3}},
            {"max", {0.3, 0.3, 0.3}},
            {"open_faces", {"x-", "x+", "y-", "y+", "z-", "z+"}}}},
          {"liquid_blocks", {{{"min", {-0.1, -0.1, -0.1}}, {"max", {0.1, 0.1, 0.1}}}}},
          {"surface_tension",
           {{"sigma", sigma}, {"curvature", curvature}, {"delta_scale", delta_scale}}}};
}

// Keeps the lattice particles with |x| < radius and renumbers them.
void cutBall(LiquidParticles& f, double radius) {
  std::vector<std::uint8_t> remove(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) remove[i] = norm(f.position[i]) < radius ? 0 : 1;
  f.removeIf(remove);
  for (std::size_t i = 0; i < f.size(); ++i) f.id[i] = static_cast<std::uint32_t>(i);
}

Vec3 centroid(const LiquidParticles& f) {
  Vec3 c{};
  for (const Vec3& x : f.position) c += x;
  return c / static_cast<double>(f.size());
}

double kineticEnergy(const LiquidParticles& f) {
  double e = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) e += 0.5 * f.mass[i] * squaredNorm(f.velocity[i]);
  return e;
}

double volumeRadius(const SimulationState& s) {
  double mass = 0.0;
  for (double m : s.liquid.mass) mass += m;
  return std::cbrt(3.0 * mass / (4.0 * std::numbers::pi * s.sph.rest_density));
}

TEST(Droplet, LaplacePressureJump) {
  const double sigma = 0.4;
  struct Case {
    const char* curvature;
    double delta_scale;
    bool clamp, checked;
  };
  for (const Case& k :
       {Case{"tangential", 2.0, true, true}, Case{"tangential", 1.0, true, false},
        Case{"normalised", 1.0, true, false}, Case{"tangential", 2.0, false, false}}) {
    const char* curvature = k.curvature;
    Simulation sim(
        parseScene(dropletScene(sigma, 2.0, 0.5, curvature, k.delta_scale, k.clamp), "droplet"),
        "wcsph_st", makeDefaultRegistry(), 1);
    ASSERT_TRUE(sim.pipeline().has("surface tension"));
    cutBall(sim.state().liquid, 8.0 * kSpacing);
    const LiquidParticles& f = sim.state().liquid;
    const double radius = volumeRadius(sim.state()), exact = 2.0 * sigma / radius;
    double sum = 0.0;
    int samples = 0;
    const double settle = 4.0, end = 6.0;
    while (sim.state().time < end) {
      sim.step();
      if (sim.state().time < settle || sim.state().step % 10 != 0) continue;
      const Vec3 c = centroid(f);
      double p = 0.0;
      int inner = 0;
      for (std::size_t i = 0; i < f.size(); ++i)
        if (norm(f.position[i] - c) < radius - kH) p += f.pressure[i], ++inner;
      sum += p / inner;
      ++samples;
    }
    ASSERT_GT(samples, 10);
    const double ratio = sum / samples / exact;
    std::printf(
        "%s, delta_scale %.0f, %s: %zu particles, R = %.4f m, interior p = %.3f Pa, "
        "2 sigma / R = %.3f Pa, ratio %.3f, kinetic energy at the end %.3e J\n",
        curvature, k.delta_scale, k.clamp ? "clamped" : "unclamped", f.size(), radius,
        sum / samples, exact, ratio, kineticEnergy(f));
    if (k.checked) {
      RecordProperty("laplace_ratio", std::to_string(ratio));
      EXPECT_NEAR(ratio, 1.0, 0.15);
    }
  }
}

TEST(Droplet, StableForTenThousandSteps) {
  const double sigma = 0.0728;
  Simulation sim(parseScene(dropletScene(sigma, 2.0, 0.05, "tangential"), "droplet"), "wcsph_st",
                 makeDefaultRegistry(), 1);
  cutBall(sim.state().liquid, 7.0 * kSpacing);
  const LiquidParticles& f = sim.state().liquid;
  const std::size_t count = f.size();
  const double radius = volumeRadius(sim.state());
  const double surface_energy = sigma * 4.0 * std::numbers::pi * radius * radius;
  double e_max = 0.0, e_late_max = 0.0, spread_max = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    ASSERT_NO_THROW(sim.step()) << "step " << k;
    const double e = kineticEnergy(f);
    e_max = std::max(e_max, e);
    if (k > 8000) e_late_max = std::max(e_late_max, e);
    if (k % 100 == 0) {
      const Vec3 c = centroid(f);
      for (const Vec3& x : f.position) spread_max = std::max(spread_max, norm(x - c));
    }
    if (k % 2000 == 0)
      std::printf("step %5d, t = %7.3f s: kinetic energy %.3e J (surface energy %.3e J)\n", k,
                  sim.state().time, e, surface_energy);
  }
  std::printf(
      "max kinetic energy %.3e J (steps 8,001-10,000: %.3e J), max distance from the "
      "centre %.3f R\n",
      e_max, e_late_max, spread_max / radius);
  EXPECT_EQ(f.size(), count);
  EXPECT_LT(e_max, surface_energy);
  EXPECT_LT(e_late_max, 1e-3 * surface_energy);  // settled: only small parasitic currents remain
  EXPECT_LT(spread_max, 1.5 * radius);
}

}  // namespace
}  // namespace wake
