// Vorticity and circulation of a newly shed filament (paper Eqs. 6-7; docs/method_choices.md) on
// numbers worked out by hand.
#include "synthesis/shed_circulation.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/smoothing_kernel.h"
#include "vortex/biot_savart.h"
#include "vortex/filament_set.h"

namespace wake {
namespace {

// Re_s = 2000, n_s = (0, 1, 0), v_j = (1.5, 0, 0) m/s, |d_sj| = 0.2 m, h = 0.5 m, V_s = 0.01 m^3,
// delta = 0.25 m, scale 1.
// Cubic spline: q = 0.2 / 0.5 = 0.4 <= 1/2, sigma = 8 / (pi h^3) = 64 / pi = 20.3718327157626,
//   W = sigma (6 q^3 - 6 q^2 + 1) = (64 / pi) (0.384 - 0.96 + 1) = 27.136 / pi = 8.63765707148334.
// n_s x v_j = (1 * 0 - 0 * 0, 0 * 1.5 - 0 * 0, 0 * 0 - 1 * 1.5) = (0, 0, -1.5).
// Eq. 6: omega_s = 2000 * (0, 0, -1.5) * 0.2 / (W * 0.01) = (0, 0, -600 / 0.0863765707148334)
//   = (0, 0, -6946.32809608592) 1/s.
// Eq. 7: Gamma = |omega_s| pi delta^2 = 6946.32809608592 * pi * 0.0625 = 1363.90833225549.
constexpr double kKernelValue = 8.63765707148334;
constexpr double kOmegaZ = -6946.32809608592;
constexpr double kGamma = 1363.90833225549;

TEST(ShedCirculation, PaperEquationsSixAndSevenByHand) {
  EXPECT_NEAR(SmoothingKernel(0.5).value(0.2), kKernelValue, 1e-12);
  const ShedVortex v =
      paperShedVortex(2000.0, {0.0, 1.0, 0.0}, {1.5, 0.0, 0.0}, 0.2, kKernelValue, 0.01, 0.25, 1.0);
  EXPECT_NEAR(v.vorticity.x, 0.0, 1e-12);
  EXPECT_NEAR(v.vorticity.y, 0.0, 1e-12);
  EXPECT_NEAR(v.vorticity.z, kOmegaZ, 1e-8);  // relative 1.5e-12
  EXPECT_NEAR(v.circulation, kGamma, 1e-8);
  // The scale multiplies Gamma only; the direction (orientation) is unchanged.
  const ShedVortex scaled = paperShedVortex(2000.0, {0.0, 1.0, 0.0}, {1.5, 0.0, 0.0}, 0.2,
                                            kKernelValue, 0.01, 0.25, 1e-3);
  EXPECT_NEAR(scaled.circulation, kGamma * 1e-3, 1e-11);
  EXPECT_EQ(scaled.vorticity, v.vorticity);
  EXPECT_THROW(paperShedVortex(2000.0, {0, 1, 0}, {1.5, 0, 0}, 0.2, 0.0, 0.01, 0.25, 1.0),
               std::invalid_argument);
  EXPECT_THROW(paperShedVortex(2000.0, {0, 1, 0}, {1.5, 0, 0}, 0.2, kKernelValue, 0.0, 0.25, 1.0),
               std::invalid_argument);
}

// Gamma = U_e^2 / (2 f): U_e = |(1.2, 0, 0.5)| = 1.3 m/s, f = 5 / s: 1.69 / 10 = 0.169 m^2/s.
// Direction: n x v = (0, 1, 0) x (1.2, 0, 0.5) = (0.5, 0, -1.2), normalised (5, 0, -12) / 13.
TEST(ShedCirculation, PhysicalModeSheddingFluxPerPeriod) {
  const ShedVortex v = physicalShedVortex({0.0, 1.0, 0.0}, {1.2, 0.0, 0.5}, 5.0);
  EXPECT_NEAR(v.circulation, 0.169, 1e-15);
  EXPECT_NEAR(v.vorticity.x, 5.0 / 13.0, 1e-15);
  EXPECT_NEAR(v.vorticity.y, 0.0, 1e-15);
  EXPECT_NEAR(v.vorticity.z, -12.0 / 13.0, 1e-15);
  // Twice the frequency sheds half per event; a flow along the normal sheds Gamma with no
  // direction (n x v = 0).
  EXPECT_NEAR(physicalShedVortex({0, 1, 0}, {1.2, 0, 0.5}, 10.0).circulation, 0.0845, 1e-15);
  const ShedVortex along = physicalShedVortex({0, 1, 0}, {0, 2, 0}, 5.0);
  EXPECT_EQ(along.vorticity, (Vec3{}));
  EXPECT_NEAR(along.circulation, 0.4, 1e-15);
  EXPECT_THROW(physicalShedVortex({0, 1, 0}, {1, 0, 0}, 0.0), std::invalid_argument);
}

// The paper mode's limit: Gamma = 4 pi delta u_max makes a straight Rosenhead-Moore line's
// peak induced speed, Gamma r / (2 pi (r^2 + delta^2)) at r = delta, exactly u_max. Checked on a
// line 100 m long (segments of 0.25 m, exact-segment quadrature, the return leg switched off):
// at z = 0 its end corrections are (delta / 50 m)^2 = 2.5e-5 relative.
TEST(ShedCirculation, CoreSpeedCirculationSpinsTheCoreAtTheGivenSpeed) {
  const double delta = 0.25, u_max = 0.75;
  const double gamma = coreSpeedCirculation(delta, u_max);
  EXPECT_NEAR(gamma, 4.0 * 3.14159265358979323846 * 0.25 * 0.75, 1e-14);
  std::vector<Vec3> nodes;
  for (int k = 0; k <= 400; ++k) nodes.push_back({0.0, 0.0, -50.0 + 0.25 * k});
  std::vector<std::uint8_t> enabled(nodes.size(), 1);
  enabled.back() = 0;  // the closing segment from the top back to the bottom
  FilamentSet line;
  line.add(nodes, gamma, delta, enabled);
  std::vector<Vec3> points, velocity;
  for (int k = 1; k <= 40; ++k) points.push_back({0.025 * k, 0.0, 0.0});
  velocity.resize(points.size());
  inducedVelocity(line, points, velocity, {BiotSavartMethod::kExactSegment});
  double peak = 0.0, at = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (norm(velocity[k]) > peak) peak = norm(velocity[k]), at = points[k].x;
  EXPECT_NEAR(at, delta, 1e-12);
  EXPECT_NEAR(peak, u_max, 1e-4 * u_max);
}

}  // namespace
}  // namespace wake
