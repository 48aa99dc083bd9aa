// Separation detection (paper Eq. 4) on a configuration computed by hand, and its two limits.
#include "vortex/separation_detection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation_state.h"

namespace wake {
namespace {

// h = 0.1 m, mu = 1 Pa s. Obstacle particle 1 at the origin moving at (0.1, 0, 0) m/s, L = 0.2 m;
// a wall particle 0 and a dry obstacle particle 2 far from the liquid. Liquid within h of
// particle 1: (0.05, 0, 0) at (1, 0, 0) m/s, rho 1000; (0, 0.05, 0) at (0.5, 0.2, 0), rho 1010.
// Beyond h: (0.2, 0, 0) at (100, 0, 0), rho 2000 (must not count).
// rho_bar = 1005, v_bar = (0.75, 0.1, 0) - (0.1, 0, 0) = (0.65, 0.1, 0), |v_bar| = sqrt(0.4325),
// Re = 1005 * sqrt(0.4325) * 0.2 / 1 = 132.1871...
std::unique_ptr<SimulationState> handState() {
  SphParameters sph;
  sph.support_radius = 0.1;
  sph.spacing = 0.05;
  sph.dynamic_viscosity = 1.0;
  const Domain box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  s->liquid.add({0.05, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0, 1000.0, 0);
  s->liquid.add({0.0, 0.05, 0.0}, {0.5, 0.2, 0.0}, 1.0, 1010.0, 1);
  s->liquid.add({0.2, 0.0, 0.0}, {100.0, 0.0, 0.0}, 1.0, 2000.0, 2);
  s->boundary.add({0.0, -0.05, 0.0}, {0.0, 1.0, 0.0}, 0);  // wall, wetted
  s->boundary.add({0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1);
  s->boundary.add({0.0, 0.0, 0.8}, {0.0, 0.0, 1.0}, 1);  // dry
  s->boundary.velocity[1] = {0.1, 0.0, 0.0};
  s->boundary.characteristic_length = {0.0, 0.2, 0.2};
  s->liquid_grid.build(s->liquid.position);
  return s;
}

TEST(SeparationDetection, HandComputedReynoldsNumber) {
  auto s = handState();
  SeparationResult r;
  detectSeparation(*s, 132.0, r);
  const double re = 1005.0 * std::sqrt(0.4325) * 0.2;
  EXPECT_NEAR(r.reynolds[1], re, 1e-9);
  EXPECT_NEAR(r.mean_density[1], 1005.0, 1e-12);
  EXPECT_NEAR(r.mean_relative_velocity[1].x, 0.65, 1e-12);
  EXPECT_NEAR(r.mean_relative_velocity[1].y, 0.1, 1e-12);
  EXPECT_EQ(r.liquid_count[1], 2u);
  EXPECT_EQ(r.liquid_count[0], 0u);  // walls are not evaluated
  EXPECT_EQ(r.liquid_count[2], 0u);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_EQ(r.points[0], 1u);
  detectSeparation(*s, 133.0, r);
  EXPECT_TRUE(r.points.empty());
}

TEST(SeparationDetection, LimitsOfTheCriticalReynoldsNumber) {
  auto s = handState();
  SeparationResult r;
  detectSeparation(*s, 0.0, r);  // every wetted obstacle particle with flow past it
  EXPECT_EQ(r.points, std::vector<std::uint32_t>{1u});
  detectSeparation(*s, 1e12, r);
  EXPECT_TRUE(r.points.empty());
}

TEST(SeparationDetection, RejectsAStaleGrid) {
  auto s = handState();
  s->liquid.add({0.5, 0.5, 0.5}, {}, 1.0, 1000.0, 3);
  SeparationResult r;
  EXPECT_THROW(detectSeparation(*s, 0.0, r), std::logic_error);
}

}  // namespace
}  // namespace wake
