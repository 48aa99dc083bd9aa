// The small closed-tank scene and the swirl measurement that the turbulence variants' scene
// tests share (vorticity_confinement_variant_test.cpp, micropolar_variant_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "variants/variant_registry.h"

namespace wake {

// A 0.4 m cube of liquid in a closed 0.6 m tank, h = 0.08 m (spacing 0.04 m, 1,000 particles).
inline nlohmann::json smallScene() {
  return {{"name", "vc"},
          {"fluid", {{"speed_of_sound", 20.0}, {"viscosity_alpha", 0.02}}},
          {"discretisation", {{"support_radius", 0.08}}},
          {"time", {{"mode", "fixed"}, {"dt", 4e-4}}},
          {"tank", {{"min", {0.0, 0.0, 0.0}}, {"max", {0.6, 0.6, 0.6}}}},
          {"liquid_blocks",
           {{{"min", {0.1, 0.1, 0.0}}, {"max", {0.5, 0.5, 0.4}}, {"hydrostatic", true}}}}};
}

// L_z about the block's vertical axis, kg m^2/s.
inline double angularMomentum(const SimulationState& s) {
  double l = 0.0;
  for (std::size_t i = 0; i < s.liquid.size(); ++i) {
    const Vec3& x = s.liquid.position[i];
    const Vec3& v = s.liquid.velocity[i];
    l += s.liquid.mass[i] * ((x.x - 0.3) * v.y - (x.y - 0.3) * v.x);
  }
  return l;
}

// Runs `variant` and wcsph side by side for `steps` steps of `scene` and expects the same liquid
// bit for bit (a variant whose own stages are left out must be plain WCSPH).
inline void expectPlainWcsph(const nlohmann::json& scene, const std::string& variant, int steps) {
  Simulation a(parseScene(scene, "plain"), variant, makeDefaultRegistry(), 1);
  Simulation b(parseScene(scene, "plain"), "wcsph", makeDefaultRegistry(), 1);
  for (int k = 0; k < steps; ++k) {
    a.step();
    b.step();
  }
  ASSERT_EQ(a.state().liquid.size(), b.state().liquid.size());
  for (std::size_t i = 0; i < a.state().liquid.size(); ++i) {
    EXPECT_EQ(a.state().liquid.position[i], b.state().liquid.position[i]) << i;
    EXPECT_EQ(a.state().liquid.velocity[i], b.state().liquid.velocity[i]) << i;
  }
}

// A Lamb-Oseen swirl about the block's vertical axis (Gamma 0.2 m^2/s, sigma 0.1 m) put on the
// liquid at rest, then `steps` steps of `variant`: the fraction of L_z left.
inline double swirlKept(const nlohmann::json& scene, const std::string& variant, int steps) {
  Simulation sim(parseScene(scene, "swirl"), variant, makeDefaultRegistry(), 1);
  LiquidParticles& f = sim.state().liquid;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.position[i].x - 0.3, y = f.position[i].y - 0.3;
    const double r2 = std::max(x * x + y * y, 1e-12);
    const double vt = 0.2 / (2.0 * std::numbers::pi * r2) * (1.0 - std::exp(-r2 / 0.01));
    f.velocity[i] = {-vt * y, vt * x, 0.0};
  }
  const double start = angularMomentum(sim.state());
  for (int k = 0; k < steps; ++k) sim.step();
  return angularMomentum(sim.state()) / start;
}

}  // namespace wake
