#include "vortex/self_induction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vortex/vortex_ring.h"

namespace wake {
namespace {

// A symmetric ring translates rigidly along its axis: after one step every node moved by the
// same displacement, which for a small step is u dt with u the node velocity before the step.
TEST(SelfInduction, OneStepTranslatesRingByItsVelocity) {
  for (TimeIntegrator scheme : {TimeIntegrator::kHeun, TimeIntegrator::kRk4}) {
    FilamentSet ring;
    ring.add(sampleRing({0, 0, 1}, 0.5, 64), 2.0, 0.05);
    std::vector<Vec3> u(64);
    inducedVelocity(ring, ring.nodes(), u, {BiotSavartMethod::kMidpoint, 1});
    const std::vector<Vec3> before(ring.nodes().begin(), ring.nodes().end());
    const double dt = 1e-3;
    SelfInductionIntegrator integrator(scheme, {BiotSavartMethod::kMidpoint, 1});
    integrator.step(ring, dt);
    for (std::size_t k = 0; k < 64; ++k) {
      const Vec3 moved = ring.nodes()[k] - before[k];
      EXPECT_NEAR(moved.z, u[0].z * dt, 1e-6 * u[0].z * dt);
      EXPECT_NEAR(std::hypot(moved.x, moved.y), 0.0, 1e-9 * u[0].z * dt);
    }
  }
}

}  // namespace
}  // namespace wake
