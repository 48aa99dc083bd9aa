// Cubic spline kernel: normalisation, compact support, gradient antisymmetry and consistency
// with the value (finite differences).
#include "core/cubic_spline_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace wake {
namespace {

TEST(CubicSplineKernel, IntegratesToOneRadially) {
  // 4 pi int_0^h W(r) r^2 dr by composite Simpson; the kernel is a piecewise cubic, so Simpson
  // on a mesh with a node at h/2 is exact up to rounding.
  for (double h : {0.01, 0.5, 3.0}) {
    const CubicSplineKernel W(h);
    const int n = 2000;
    const double dr = h / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double r = k * dr;
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += w * W.value(r) * r * r;
    }
    EXPECT_NEAR(4.0 * std::numbers::pi * sum * dr / 3.0, 1.0, 1e-10) << "h = " << h;
  }
}

TEST(CubicSplineKernel, LatticeSumIsOne) {
  // Sum over a fine cubic lattice approximates the volume integral to O(dx^2).
  const double h = 1.0, dx = h / 20.0;
  const CubicSplineKernel W(h);
  double sum = 0.0;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = -20; k <= 20; ++k) sum += W.value(dx * std::sqrt(double(i * i + j * j + k * k)));
  EXPECT_NEAR(sum * dx * dx * dx, 1.0, 2e-3);
}

TEST(CubicSplineKernel, CompactSupport) {
  const CubicSplineKernel W(0.5);
  EXPECT_GT(W.value(0.0), 0.0);
  EXPECT_GT(W.value(0.4999), 0.0);
  EXPECT_EQ(W.value(0.5), 0.0);
  EXPECT_EQ(W.value(0.7), 0.0);
  EXPECT_EQ(W.derivativeOverR(0.5), 0.0);
  EXPECT_EQ(W.gradient({0.6, 0.0, 0.0}), (Vec3{0, 0, 0}));
  EXPECT_TRUE(std::isfinite(W.derivativeOverR(0.0)));
  EXPECT_EQ(W.gradient({0.0, 0.0, 0.0}), (Vec3{0, 0, 0}));
}

TEST(CubicSplineKernel, GradientIsAntisymmetricAndMatchesFiniteDifferences) {
  const double h = 0.3;
  const CubicSplineKernel W(h);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-h, h);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 xij{u(rng), u(rng), u(rng)};
    const Vec3 g = W.gradient(xij), g_back = W.gradient(-xij);
    EXPECT_EQ(g.x, -g_back.x);
    EXPECT_EQ(g.y, -g_back.y);
    EXPECT_EQ(g.z, -g_back.z);
    const double eps = 1e-6 * h;
    for (int a = 0; a < 3; ++a) {
      Vec3 plus = xij, minus = xij;
      plus[a] += eps;
      minus[a] -= eps;
      const double fd = (W.value(norm(plus)) - W.value(norm(minus))) / (2.0 * eps);
      EXPECT_NEAR(g[a], fd, 1e-6 * (std::abs(fd) + W.value(0.0) / h)) << "axis " << a;
    }
  }
}

TEST(CubicSplineKernel, TwoRadiiCoexist) {
  const CubicSplineKernel small(0.1), large(1.0);
  EXPECT_EQ(small.supportRadius(), 0.1);
  EXPECT_EQ(large.supportRadius(), 1.0);
  EXPECT_NEAR(small.value(0.0) / large.value(0.0), 1000.0, 1e-9);
}

}  // namespace
}  // namespace wake
