// Properties of the induced field of a ring that hold for any discretisation: a dipole far field,
// zero divergence, and finite values on the filament however small the core.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "method_params.h"
#include "ring_cases.h"
#include "vortex/vortex_ring.h"

namespace wake {
namespace {

class RingField : public ::testing::TestWithParam<BiotSavartMethod> {};

Vec3 velocityAt(const FilamentSet& ring, const Vec3& x, const BiotSavartOptions& options) {
  Vec3 u;
  inducedVelocity(ring, std::span<const Vec3>(&x, 1), std::span<Vec3>(&u, 1), options);
  return u;
}

// A closed ring's far field is a dipole: |u| ~ r^-3, with O((R/r)^2) corrections. Measured along
// an oblique direction between r = 40 R and 80 R; tolerance 0.01 on the exponent.
TEST_P(RingField, FarFieldDecaysAsDipole) {
  ring_cases::RingCase c;
  c.segments = 256;
  c.options.method = GetParam();
  const FilamentSet ring = ring_cases::makeRing(c);
  const Vec3 direction = Vec3{0.3, -0.5, 0.8} / norm(Vec3{0.3, -0.5, 0.8});
  const double near = norm(velocityAt(ring, 40.0 * c.radius * direction, c.options));
  const double far = norm(velocityAt(ring, 80.0 * c.radius * direction, c.options));
  EXPECT_NEAR(std::log2(far / near), -3.0, 0.01);
}

// Each term t x r g(|r|) is the curl of t G(|r|), so the discrete field is exactly solenoidal;
// central differences (step 1e-4 R) at 40 seeded points at least 0.2 R from the ring must give
// |div u| below 1e-6 of the largest velocity-gradient entry.
TEST_P(RingField, IsDivergenceFree) {
  ring_cases::RingCase c;
  c.segments = 128;
  c.options.method = GetParam();
  const FilamentSet ring = ring_cases::makeRing(c);
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  const double h = 1e-4 * c.radius;
  int tested = 0;
  while (tested < 40) {
    const Vec3 x{coord(rng), coord(rng), coord(rng)};
    const double from_circle = std::hypot(std::hypot(x.x, x.y) - c.radius, x.z);
    if (from_circle < 0.2 * c.radius) continue;
    double divergence = 0.0, largest = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 step;
      step[axis] = h;
      const Vec3 du =
          (velocityAt(ring, x + step, c.options) - velocityAt(ring, x - step, c.options)) /
          (2.0 * h);
      divergence += du[axis];
      largest = std::max({largest, std::abs(du.x), std::abs(du.y), std::abs(du.z)});
    }
    EXPECT_LT(std::abs(divergence), 1e-6 * largest)
        << "at (" << x.x << ", " << x.y << ", " << x.z << ")";
    ++tested;
  }
}

// On the nodes, on the segment midpoints and on the line through a segment, for delta/R = 0.1
// down to 1e-9, every velocity is finite.
TEST_P(RingField, FiniteOnFilamentForVanishingCore) {
  for (double core : {0.1, 1e-5, 1e-9}) {
    ring_cases::RingCase c;
    c.segments = 64;
    c.core_radius = core;
    c.options.method = GetParam();
    const FilamentSet ring = ring_cases::makeRing(c);
    const auto nodes = ring.nodes();
    std::vector<Vec3> points(nodes.begin(), nodes.end());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Vec3 t = nodes[(k + 1) % nodes.size()] - nodes[k];
      points.push_back(nodes[k] + 0.5 * t);   // midpoint
      points.push_back(nodes[k] + 1.5 * t);   // on the segment's line, beyond its end
      points.push_back(nodes[k] + 0.25 * t);  // inside the segment
    }
    std::vector<Vec3> u(points.size());
    inducedVelocity(ring, points, u, c.options);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_TRUE(isFinite(u[i])) << "delta = " << core << ", point " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, RingField, test::bothBiotSavartMethods(), test::methodTestName);

}  // namespace
}  // namespace wake
