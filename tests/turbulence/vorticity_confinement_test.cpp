// Vorticity confinement (turbulence/vorticity_confinement.h) on hand-built lattices against exact
// answers:
//  - a linear velocity field: the SPH curl is c x the exact curl at every particle with a full
//    neighbourhood, c = (1/3) trace sum_j V_j gradW_ij (x_j - x_i), the lattice's quadrature of
//    the identity (exactly 1 in the continuum);
//  - solid-body rotation (uniform omega): no confinement force where the neighbourhood is full
//    (|omega| has no gradient);
//  - a Lamb-Oseen vortex, omega_z = Gamma / (pi sigma^2) exp(-r^2 / sigma^2): N = -r_hat, so
//    a = epsilon h omega^2 theta_hat, and the power sum_i m_i a_i . v_i is positive.
// On the lattice blocks of lattice_block.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>

#include "core/simulation_state.h"
#include "lattice_block.h"
#include "turbulence/vorticity_confinement.h"

namespace wake {
namespace {

TEST(VorticityConfinement, CurlOfALinearFieldIsExactUpToTheLatticeSum) {
  // v = A x with curl (a, b, c) = (0.7 - (-0.4), 0.2 - 0.9, 1.5 - (-0.5)) = (1.1, -0.7, 2.0) 1/s,
  // and a divergent, symmetric part that has no curl.
  const auto v = [](Vec3 x) {
    return Vec3{0.3 * x.x - 0.5 * x.y + 0.2 * x.z, 1.5 * x.x - 0.1 * x.y - 0.4 * x.z,
                0.9 * x.x + 0.7 * x.y + 0.6 * x.z};
  };
  auto s = lattice(6, 6, v);
  std::vector<Vec3> w;
  computeVorticity(*s, w);
  const double c = latticeIdentity(*s);
  std::printf("lattice identity c = %.6f\n", c);
  EXPECT_NEAR(c, 1.0, 0.025);  // 1.0200 measured
  const Vec3 exact{1.1, -0.7, 2.0};
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s->liquid.size(); ++i)
    if (inside(s->liquid.position[i], 6, 6, kH)) {
      EXPECT_NEAR(norm(w[i] - exact * c), 0.0, 1e-12) << i;
      ++checked;
    }
  EXPECT_EQ(checked, 8u * 8u * 8u);
}

TEST(VorticityConfinement, NoForceInUniformRotation) {
  constexpr double kOmega = 3.0;  // rad/s about z: omega = 6 1/s everywhere
  auto s = lattice(8, 8, [](Vec3 x) { return Vec3{-kOmega * x.y, kOmega * x.x, 0.0}; });
  VorticityConfinementField field;
  computeVorticity(*s, field.vorticity);
  computeConfinement(*s, 1.0, field);
  double interior = 0.0, edge = 0.0;
  for (std::size_t i = 0; i < s->liquid.size(); ++i) {
    const double a = norm(field.acceleration[i]);
    if (inside(s->liquid.position[i], 8, 8, 2.0 * kH))
      interior = std::max(interior, a);
    else
      edge = std::max(edge, a);
  }
  std::printf("max |a|: %.3g m/s^2 with a full neighbourhood, %.3g at the block's edge\n", interior,
              edge);
  EXPECT_EQ(interior, 0.0);
  // The block's edge, where the sums are one-sided, does see a gradient of |omega|: the test
  // would pass for a stage that never pushes, so show that it does there.
  EXPECT_GT(edge, 0.1 * kH * 36.0);
}

struct LambOseenError {
  double worst = 0.0, worst_angle = 0.0, power = 0.0;  // relative, rad, W
  std::size_t checked = 0;
};

// The vortex of core sigma on a lattice of half-width n spacings (6 spacings tall), its
// confinement compared with c^2 epsilon h omega^2 theta_hat (c: the lattice sum, which scales
// omega) at particles 0.3-1.5 sigma from the axis and 2 h inside the block.
LambOseenError lambOseen(double sigma, int n) {
  constexpr double kGamma = 0.5, kEpsilon = 0.5;
  const double peak = kGamma / (std::numbers::pi * sigma * sigma);
  auto s = lattice(n, 6, [sigma](Vec3 x) {
    const double r2 = x.x * x.x + x.y * x.y;
    const double vt =
        kGamma / (2.0 * std::numbers::pi * r2) * (1.0 - std::exp(-r2 / (sigma * sigma)));
    return Vec3{-vt * x.y, vt * x.x, 0.0};  // v_theta theta_hat, theta_hat = (-y, x) / r
  });
  VorticityConfinementField field;
  computeVorticity(*s, field.vorticity);
  computeConfinement(*s, kEpsilon, field);
  const double c = latticeIdentity(*s);
  LambOseenError e;
  const LiquidParticles& f = s->liquid;
  for (std::size_t i = 0; i < f.size(); ++i) {
    e.power += f.mass[i] * dot(field.acceleration[i], f.velocity[i]);
    const Vec3 x = f.position[i];
    const double r = std::hypot(x.x, x.y);
    if (!inside(x, n, 6, 2.0 * kH) || r < 0.3 * sigma || r > 1.5 * sigma) continue;
    const double w = c * peak * std::exp(-r * r / (sigma * sigma));
    const Vec3 exact = Vec3{-x.y / r, x.x / r, 0.0} * (kEpsilon * kH * w * w);
    const Vec3& a = field.acceleration[i];
    e.worst = std::max(e.worst, norm(a - exact) / norm(exact));
    e.worst_angle =
        std::max(e.worst_angle, std::acos(std::min(1.0, dot(a, exact) / (norm(a) * norm(exact)))));
    ++e.checked;
  }
  return e;
}

// The error is the SPH sums' truncation, O((h / sigma)^2): halving h / sigma divides it by about
// 4 (measured 0.0626 at sigma = 2.5 h, 0.0166 at 5 h, the ratio 3.77). Direction within 0.003 rad.
TEST(VorticityConfinement, LambOseenVortexMatchesTheClosedForm) {
  const LambOseenError coarse = lambOseen(0.25, 12), fine = lambOseen(0.5, 24);
  for (const LambOseenError& e : {coarse, fine})
    std::printf(
        "%zu particles at 0.3-1.5 sigma: worst relative error %.4f, worst angle %.4f rad; "
        "power %.4g W\n",
        e.checked, e.worst, e.worst_angle, e.power);
  ASSERT_GT(coarse.checked, 200u);
  EXPECT_LT(coarse.worst, 0.08);
  EXPECT_LT(fine.worst, 0.25 * coarse.worst * 1.2);  // second order, 20 % slack
  EXPECT_LT(coarse.worst_angle, 0.01);
  EXPECT_LT(fine.worst_angle, 0.01);
  EXPECT_GT(coarse.power, 0.0);  // it adds kinetic energy
  EXPECT_GT(fine.power, 0.0);
}

// The stage keeps each pair's kernel factor from the omega pass for the eta pass: its omega and
// acceleration equal the two public passes' (which evaluate the kernel in both) bit for bit.
TEST(VorticityConfinement, TheStageEqualsThePublicPassesExactly) {
  auto s = lattice(8, 8, [](Vec3 x) {
    const double r2 = x.x * x.x + x.y * x.y + 0.01;
    return Vec3{-x.y, x.x, 0.2 * x.x * x.y} * (1.0 - std::exp(-r2)) / r2;
  });
  VorticityConfinementField passes;
  computeVorticity(*s, passes.vorticity);
  computeConfinement(*s, 0.7, passes);
  auto field = std::make_shared<VorticityConfinementField>();
  makeVorticityConfinementStage({0.7}, field).run(*s);
  EXPECT_EQ(field->pair_weight.size(), s->liquid_neighbours.totalPairs());
  std::size_t pushed = 0;
  for (std::size_t i = 0; i < s->liquid.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(field->vorticity[i][a], passes.vorticity[i][a]) << i;
      ASSERT_EQ(field->acceleration[i][a], passes.acceleration[i][a]) << i;
    }
    if (norm(passes.acceleration[i]) > 0.0) ++pushed;
  }
  EXPECT_GT(pushed, s->liquid.size() / 2);  // the comparison is not of zeros
}

TEST(VorticityConfinement, RejectsABadEpsilonAndAMissingVorticity) {
  auto s = lattice(2, 2, [](Vec3) { return Vec3{}; });
  VorticityConfinementField field;
  EXPECT_THROW(computeConfinement(*s, 1.0, field), std::invalid_argument);
  computeVorticity(*s, field.vorticity);
  EXPECT_THROW(computeConfinement(*s, -1.0, field), std::invalid_argument);
  EXPECT_THROW(computeConfinement(*s, std::nan(""), field), std::invalid_argument);
  EXPECT_NO_THROW(computeConfinement(*s, 0.0, field));
}

}  // namespace
}  // namespace wake
