// Prescribed obstacle paths: exact offsets and velocities of the closed forms.
#include "core/prescribed_path.h"

#include <gtest/gtest.h>

namespace wake {
namespace {

TEST(PrescribedPath, RestAndConstantVelocity) {
  EXPECT_FALSE(PrescribedPath::rest().moves());
  EXPECT_EQ(PrescribedPath::rest().offset(3.0), (Vec3{0, 0, 0}));
  const PrescribedPath p = PrescribedPath::constantVelocity({1.5, -0.5, 0});
  EXPECT_TRUE(p.moves());
  EXPECT_EQ(p.offset(2.0), (Vec3{3.0, -1.0, 0}));
  EXPECT_EQ(p.velocity(7.0), (Vec3{1.5, -0.5, 0}));
}

TEST(PrescribedPath, PiecewiseLinearInterpolatesAndHolds) {
  const PrescribedPath p =
      PrescribedPath::piecewiseLinear({{1.0, {0, 0, 0}}, {3.0, {4, 0, 0}}, {4.0, {4, 2, 0}}});
  EXPECT_EQ(p.offset(0.5), (Vec3{0, 0, 0}));
  EXPECT_EQ(p.velocity(0.5), (Vec3{0, 0, 0}));
  EXPECT_EQ(p.offset(2.0), (Vec3{2, 0, 0}));
  EXPECT_EQ(p.velocity(2.0), (Vec3{2, 0, 0}));
  EXPECT_EQ(p.offset(3.5), (Vec3{4, 1, 0}));
  EXPECT_EQ(p.velocity(3.5), (Vec3{0, 2, 0}));
  EXPECT_EQ(p.offset(9.0), (Vec3{4, 2, 0}));
  EXPECT_EQ(p.velocity(9.0), (Vec3{0, 0, 0}));
}

TEST(PrescribedPath, RejectsBadWaypoints) {
  EXPECT_THROW(PrescribedPath::piecewiseLinear({{0.0, {}}}), std::invalid_argument);
  EXPECT_THROW(PrescribedPath::piecewiseLinear({{1.0, {}}, {1.0, {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace wake
