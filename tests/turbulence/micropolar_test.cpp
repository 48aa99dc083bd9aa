// The micropolar model's operators (turbulence/micropolar.h) on hand-built lattice blocks against
// exact answers:
//  - a rigidly rotating block whose micro-rotation equals its angular velocity is in
//    equilibrium at every particle, its faces and corners included (the corrected curls are
//    exact for linear fields): no linear force, and omega stays put for 100 steps;
//  - spin-up: under a fixed rigid rotation Omega, omega follows backward Euler's
//    Omega (1 - (1 + 2 k dt)^-n), k = nu_t / Theta, to round-off, and converges to the closed
//    form Omega (1 - exp(-2 k t)) at first order in dt;
//  - the curl of a linear micro-rotation field is exact at every particle;
//  - the Laplacian of a quadratic field is c_L x the exact one in the interior, c_L the
//    lattice's quadrature of Brookshaw's form;
//  - diffusion conserves sum_i m_i omega_i to round-off with unequal densities, keeps a maximum
//    principle, and sub-steps when nu_omega dt is large;
//  - linear and total (orbital + spin) angular momentum are conserved for fields that vanish
//    before the block's faces, up to the SPH sums' truncation, at second order in h / sigma.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/simulation_state.h"
#include "lattice_block.h"
#include "turbulence/micropolar.h"

namespace wake {
namespace {

// A lattice block with the model's field declared, as the micropolar pipeline declares it.
std::unique_ptr<SimulationState> micropolarLattice(int n, int nz,
                                                   const std::function<Vec3(Vec3)>& v) {
  auto s = lattice(n, nz, v);
  s->liquid.declare(kMicroRotation);
  return s;
}

Vec3 rigid(const Vec3& omega, const Vec3& x) {
  return cross(omega, x);
}

TEST(Micropolar, RigidlyRotatingBlockIsInEquilibriumUpToItsCorners) {
  const Vec3 omega{0.4, -0.7, 1.2};  // rad/s
  auto s = micropolarLattice(5, 5, [&](Vec3 x) { return rigid(omega, x); });
  LiquidParticles& f = s->liquid;
  std::fill(f.field(kMicroRotation).begin(), f.field(kMicroRotation).end(), omega);
  MicropolarParameters p;
  auto field = std::make_shared<MicropolarField>();
  auto [coupling, update] = makeMicropolarStages(p, field);
  coupling.run(*s);
  double worst_curl = 0.0, worst_a = 0.0;
  std::size_t corrected = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    corrected += field->corrected[i];
    worst_curl = std::max(worst_curl, norm(field->velocity_curl[i] - omega * 2.0));
    worst_a = std::max(worst_a, norm(f.acceleration[i]));
  }
  std::printf("curl(v) - 2 Omega: worst %.3g 1/s over %zu particles\n", worst_curl, f.size());
  EXPECT_EQ(corrected, f.size());  // the corners too: 7 neighbours within h
  EXPECT_LT(worst_curl, 1e-11);
  EXPECT_EQ(worst_a, 0.0);  // uniform omega: every omega_j - omega_i is exactly 0
  s->dt = 1e-3;
  for (int k = 0; k < 100; ++k) update.run(*s);
  double drift = 0.0;
  for (const Vec3& w : f.field(kMicroRotation)) drift = std::max(drift, norm(w - omega));
  EXPECT_LT(drift, 1e-11);
}

struct SpinUp {
  double worst_discrete = 0.0;  // against backward Euler's closed form, relative
  double error = 0.0;           // against exp(-2 k t), relative, at t = T
};

SpinUp spinUp(double dt, int steps) {
  const Vec3 omega{0.0, 0.0, 2.0};
  auto s = micropolarLattice(3, 3, [&](Vec3 x) { return rigid(omega, x); });
  MicropolarParameters p;
  p.coupling_viscosity = 0.15;
  p.inverse_microinertia = 50.0;  // 2 k = 15 1/s
  const double k = p.coupling_viscosity * p.inverse_microinertia;
  MicropolarField field;
  computeMicropolarCurls(*s, field);  // v is held fixed: the curls stay
  for (int n = 0; n < steps; ++n) advanceMicroRotation(*s, p, field, dt);
  const Vec3 discrete = omega * (1.0 - std::pow(1.0 + 2.0 * k * dt, -steps));
  const Vec3 exact = omega * (1.0 - std::exp(-2.0 * k * dt * steps));
  SpinUp r;
  for (const Vec3& w : s->liquid.field(kMicroRotation))
    r.worst_discrete = std::max(r.worst_discrete, norm(w - discrete) / norm(discrete));
  r.error = norm(discrete - exact) / norm(exact);
  return r;
}

TEST(Micropolar, SpinRelaxesTowardsHalfTheVorticityAtTheClosedFormRate) {
  const SpinUp coarse = spinUp(0.01, 20), fine = spinUp(0.005, 40);
  std::printf("omega at t = 0.2 s against exp(-2 k t): %.4f (dt 0.01), %.4f (dt 0.005)\n",
              coarse.error, fine.error);
  EXPECT_LT(coarse.worst_discrete, 1e-12);
  EXPECT_LT(fine.worst_discrete, 1e-12);
  EXPECT_GT(coarse.error / fine.error, 1.8);  // first order in dt
  EXPECT_LT(coarse.error / fine.error, 2.2);
}

TEST(Micropolar, CurlOfALinearMicroRotationIsExactEverywhere) {
  auto s = micropolarLattice(4, 4, [](Vec3) { return Vec3{}; });
  LiquidParticles& f = s->liquid;
  // omega = B x, curl = (B_zy - B_yz, B_xz - B_zx, B_yx - B_xy) = (0.7 + 0.4, 0.2 - 0.9, 1.5 + 0.5)
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 x = f.position[i];
    f.field(kMicroRotation)[i] = {0.3 * x.x - 0.5 * x.y + 0.2 * x.z,
                                  1.5 * x.x - 0.1 * x.y - 0.4 * x.z,
                                  0.9 * x.x + 0.7 * x.y + 0.6 * x.z};
  }
  MicropolarParameters p;
  auto field = std::make_shared<MicropolarField>();
  auto stages = makeMicropolarStages(p, field);
  stages.first.run(*s);
  const Vec3 exact{1.1, -0.7, 2.0};
  double worst = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    worst = std::max(worst, norm(field->rotation_curl[i] - exact));
    EXPECT_LT(norm(f.acceleration[i] - exact * p.coupling_viscosity), 1e-10) << i;
  }
  EXPECT_LT(worst, 1e-10);
}

// c_L = -(1/3) sum_j V_j r^4 W'(r)/r / (r^2 + 0.01 h^2) over the lattice's offsets: Brookshaw's
// form on a lattice gives c_L trace(H) for a quadratic field of Hessian H (1 in the continuum).
double brookshawLatticeSum(const SimulationState& s) {
  double sum = 0.0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        const double r2 = kS * kS * (i * i + j * j + k * k);
        sum += kS * kS * kS * r2 * r2 * s.kernel.derivativeOverR(std::sqrt(r2)) /
               (r2 + 0.01 * kH * kH);
      }
  return -sum / 3.0;
}

TEST(Micropolar, LaplacianOfAQuadraticIsExactUpToTheLatticeSum) {
  auto s = micropolarLattice(5, 5, [](Vec3) { return Vec3{}; });
  LiquidParticles& f = s->liquid;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 x = f.position[i];
    const double q = x.x * x.x + 2.0 * x.y * x.y - 0.5 * x.z * x.z + x.x * x.y;  // lap = 5
    f.field(kMicroRotation)[i] = {q, -2.0 * q, 0.0};
  }
  std::vector<Vec3> lap;
  const double d_max = microRotationLaplacian(*s, f.field(kMicroRotation), lap);
  const double c = brookshawLatticeSum(*s);
  std::printf("Brookshaw lattice sum c_L = %.6f, max diagonal %.4g 1/m^2\n", c, d_max);
  EXPECT_NEAR(c, 1.0, 0.1);
  EXPECT_GT(d_max, 0.0);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (inside(f.position[i], 5, 5, kH)) {
      EXPECT_NEAR(lap[i].x, 5.0 * c, 1e-9) << i;
      EXPECT_NEAR(lap[i].y, -10.0 * c, 1e-9) << i;
      ++checked;
    }
  EXPECT_EQ(checked, 6u * 6u * 6u);
}

TEST(Micropolar, DiffusionConservesTotalSpinAndKeepsAMaximumPrinciple) {
  auto s = micropolarLattice(4, 4, [](Vec3) { return Vec3{}; });
  LiquidParticles& f = s->liquid;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.field(kMicroRotation)[i] = {u(rng), u(rng), u(rng)};
    f.density[i] *= 1.0 + 0.05 * u(rng);  // unequal: V_j = m_j / rho_j would not conserve
  }
  auto total = [&] {
    Vec3 t{};
    for (std::size_t i = 0; i < f.size(); ++i) t += f.field(kMicroRotation)[i] * f.mass[i];
    return t;
  };
  auto largest = [&] {
    double m = 0.0;
    for (const Vec3& w : f.field(kMicroRotation))
      m = std::max({m, std::abs(w.x), std::abs(w.y), std::abs(w.z)});
    return m;
  };
  const Vec3 before = total();
  const double peak = largest();
  MicropolarParameters p;
  p.coupling_viscosity = 0.0;  // diffusion alone
  p.spin_viscosity = 2.0;      // nu_omega dt D of order 10: sub-steps
  MicropolarField field;
  computeMicropolarCurls(*s, field);
  advanceMicroRotation(*s, p, field, 0.01);
  std::printf("diffusion sub-steps: %d; largest component %.3f -> %.3f\n", field.diffusion_substeps,
              peak, largest());
  EXPECT_GT(field.diffusion_substeps, 1);
  EXPECT_LT(norm(total() - before), 1e-13 * f.mass[0] * static_cast<double>(f.size()));
  EXPECT_LE(largest(), peak);
  EXPECT_LT(largest(), 0.2 * peak);  // and it did diffuse: 0.999 -> 0.080 in 71 sub-steps
}

struct Balance {
  double linear = 0.0, angular = 0.0;  // relative residuals
};

// Gaussian fields of width sigma centred in a block of half-width n spacings (they are below
// exp(-16) at its faces): omega = w0 exp(-r^2/sigma^2) (0.3, -0.2, 1), v = a swirl about z
// times the same envelope. Rates of P = sum m v and L = sum m (x x v + Theta omega).
Balance momentumBalance(double sigma, int n) {
  auto envelope = [sigma](Vec3 x) { return std::exp(-squaredNorm(x) / (sigma * sigma)); };
  auto s = micropolarLattice(n, n, [&](Vec3 x) {
    return Vec3{-x.y, x.x, 0.2 * x.x} * (3.0 * envelope(x));
  });
  LiquidParticles& f = s->liquid;
  for (std::size_t i = 0; i < f.size(); ++i)
    f.field(kMicroRotation)[i] = Vec3{0.3, -0.2, 1.0} * (2.0 * envelope(f.position[i]));
  MicropolarParameters p;
  MicropolarField field;
  computeMicropolarCurls(*s, field);
  const double k = p.coupling_viscosity * p.inverse_microinertia;
  Vec3 dP{}, dL{};
  double sp = 0.0, sl = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 a = field.rotation_curl[i] * p.coupling_viscosity;
    // Theta domega/dt without diffusion (which conserves sum m omega on its own, above).
    const Vec3 spin =
        (field.velocity_curl[i] - f.field(kMicroRotation)[i] * 2.0) * (k / p.inverse_microinertia);
    dP += a * f.mass[i];
    dL += (cross(f.position[i], a) + spin) * f.mass[i];
    sp += f.mass[i] * norm(a);
    sl += f.mass[i] * (norm(cross(f.position[i], a)) + norm(spin));
  }
  return {norm(dP) / sp, norm(dL) / sl};
}

TEST(Micropolar, MomentaAreConservedForFieldsInsideTheBlock) {
  const Balance coarse = momentumBalance(0.2, 16), fine = momentumBalance(0.4, 32);
  std::printf("residual dP/dt %.3g -> %.3g, dL/dt %.3g -> %.3g (sigma 2 h -> 4 h)\n", coarse.linear,
              fine.linear, coarse.angular, fine.angular);
  // Measured: dP/dt 1.3e-16 (the lattice's symmetry makes the sum exact), dL/dt 3.8e-7 -> 4.5e-8,
  // a ratio of 8.4 for sigma / h doubled: at least second order.
  EXPECT_LT(coarse.linear, 1e-13);
  EXPECT_LT(fine.linear, 1e-13);
  EXPECT_LT(coarse.angular, 2e-6);
  EXPECT_LT(fine.angular, 0.25 * coarse.angular);
}

TEST(Micropolar, RejectsBadParametersAndMismatchedFields) {
  auto s = micropolarLattice(2, 2, [](Vec3) { return Vec3{}; });
  MicropolarParameters p;
  MicropolarField field;
  EXPECT_THROW(advanceMicroRotation(*s, p, field, 1e-3), std::invalid_argument);  // no curls yet
  computeMicropolarCurls(*s, field);
  EXPECT_THROW(advanceMicroRotation(*s, p, field, 0.0), std::invalid_argument);
  for (double MicropolarParameters::*key :
       {&MicropolarParameters::coupling_viscosity, &MicropolarParameters::inverse_microinertia,
        &MicropolarParameters::spin_viscosity}) {
    MicropolarParameters bad;
    bad.*key = -1.0;
    EXPECT_THROW(advanceMicroRotation(*s, bad, field, 1e-3), std::invalid_argument);
    EXPECT_THROW(makeMicropolarStages(bad), std::invalid_argument);
    bad.*key = std::nan("");
    EXPECT_THROW(makeMicropolarStages(bad), std::invalid_argument);
  }
  s->liquid.field(kMicroRotation).pop_back();
  EXPECT_THROW(computeMicropolarCurls(*s, field), std::invalid_argument);
}

}  // namespace
}  // namespace wake
