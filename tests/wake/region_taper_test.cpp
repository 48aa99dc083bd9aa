// The taper of u' at Cv's faces (wake_region.h taperWeight, WakeParameters::region_taper): the
// closed form r(q) = 3 q^2 - 2 q^3 per horizontal axis, 0 on the faces, 1 a taper inside, C1
// across q = 0 and q = 1 (one-sided slopes agree to O(step)), no taper along z; and
// addInducedVelocity applies it to the u' it adds and records.
#include <gtest/gtest.h>

#include <cmath>

#include "synthesis/induced_velocity_superposition.h"
#include "synthesis/wake_region.h"

namespace wake {
namespace {

const Domain kRegion{{0.0, -2.0, -1.0}, {10.0, 2.0, 3.0}};

TEST(RegionTaper, ClosedFormOnEachHorizontalAxis) {
  const double t = 0.8;
  EXPECT_EQ(taperWeight(kRegion, {5.0, 0.0, 0.0}, t), 1.0);
  EXPECT_EQ(taperWeight(kRegion, {5.0, 0.0, 0.0}, 0.0), 1.0);  // no taper: the cut
  EXPECT_EQ(taperWeight(kRegion, {0.0, 0.0, 0.0}, t), 0.0);
  EXPECT_EQ(taperWeight(kRegion, {5.0, 2.0, 0.0}, t), 0.0);
  for (const double d : {0.1, 0.3, 0.5, 0.79}) {
    const double q = d / t, r = q * q * (3.0 - 2.0 * q);
    EXPECT_NEAR(taperWeight(kRegion, {d, 0.0, 0.0}, t), r, 1e-15);
    EXPECT_NEAR(taperWeight(kRegion, {10.0 - d, 0.0, 0.0}, t), r, 1e-14);
    EXPECT_NEAR(taperWeight(kRegion, {5.0, -2.0 + d, 0.0}, t), r, 1e-15);
    // A corner: the product of the two axes' ramps.
    EXPECT_NEAR(taperWeight(kRegion, {d, 2.0 - d, 0.0}, t), r * r, 1e-15);
    // Cv's top and bottom faces are not tapered.
    EXPECT_EQ(taperWeight(kRegion, {5.0, 0.0, -1.0 + 0.01 * d}, t), 1.0);
  }
  // C1: the slope is 0 on both sides of the face and of q = 1.
  const double e = 1e-6;
  for (const double d : {0.0, t}) {
    const double left =
        (taperWeight(kRegion, {d, 0.0, 0.0}, t) - taperWeight(kRegion, {d - e, 0.0, 0.0}, t)) / e;
    const double right =
        (taperWeight(kRegion, {d + e, 0.0, 0.0}, t) - taperWeight(kRegion, {d, 0.0, 0.0}, t)) / e;
    EXPECT_NEAR(left, 0.0, 1e-5);
    EXPECT_NEAR(right, 0.0, 1e-5);
  }
}

TEST(RegionTaper, SuperpositionAddsTheTaperedField) {
  LiquidParticles liquid;
  std::uint32_t id = 0;
  for (const double x : {0.2, 1.0, 5.0, 9.9, 11.0})
    liquid.add({x, 0.0, 0.0}, {}, 1.0, 1000.0, id++);
  liquid.declare(kInducedVelocity);
  const InducedVelocityField field = [](std::span<const Vec3> x, std::span<Vec3> u) {
    for (std::size_t i = 0; i < x.size(); ++i) u[i] = {0.0, 2.0, 0.0};
  };
  SuperpositionWork work;
  const SuperpositionResult r = addInducedVelocity(liquid, kRegion, field, work, 0.8);
  EXPECT_EQ(r.liquid_in_region, 4u);
  const double q = 0.2 / 0.8;
  EXPECT_NEAR(liquid.velocity[0].y, 2.0 * q * q * (3.0 - 2.0 * q), 1e-15);
  EXPECT_EQ(liquid.velocity[1].y, 2.0);
  EXPECT_EQ(liquid.velocity[2].y, 2.0);
  EXPECT_NEAR(liquid.field(kInducedVelocity)[3].y, 2.0 * 0.125 * 0.125 * (3.0 - 0.25), 1e-14);
  EXPECT_EQ(liquid.velocity[4].y, 0.0);  // outside Cv
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(liquid.velocity[i].y, liquid.field(kInducedVelocity)[i].y);
  EXPECT_EQ(r.max_induced_speed, 2.0);
}

}  // namespace
}  // namespace wake
