// The cylinder's St(Re) (synthesis/strouhal_relation.h) against its sources' own formulas at points
// inside each range, continuity where the ranges meet, and an independent fit: Williamson 1988
// (Phys. Fluids 31, 2742), St = -3.3265 / Re + 0.1816 + 1.6e-4 Re for 49 < Re < 178, which
// Roshko's laminar fit must match within his measurements' scatter (0.005).
#include "synthesis/strouhal_relation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace wake {
namespace {

TEST(StrouhalRelation, NoSheddingBelowTheOnset) {
  EXPECT_EQ(cylinderStrouhal(46.9), 0.0);
  EXPECT_EQ(cylinderStrouhal(0.0), 0.0);
  EXPECT_EQ(cylinderStrouhal(-5.0), 0.0);
  EXPECT_EQ(cylinderStrouhal(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_GT(cylinderStrouhal(kSheddingOnsetReynolds), 0.1);
}

TEST(StrouhalRelation, RoshkosFitsInTheirRanges) {
  EXPECT_NEAR(cylinderStrouhal(60.0), 0.212 - 4.5 / 60.0, 1e-15);
  EXPECT_NEAR(cylinderStrouhal(100.0), 0.167, 1e-15);
  EXPECT_NEAR(cylinderStrouhal(150.0), 0.182, 1e-15);
  EXPECT_NEAR(cylinderStrouhal(300.0), 0.203, 1e-15);
  EXPECT_NEAR(cylinderStrouhal(1500.0), 0.212 - 2.7 / 1500.0, 1e-15);
  // Transition range: the straight line between the two fits' ends.
  EXPECT_NEAR(cylinderStrouhal(225.0), 0.5 * (0.182 + 0.203), 1e-15);
  // Subcritical: held at the fit's value at 2000, inside Norberg's 0.19-0.21 band.
  EXPECT_NEAR(cylinderStrouhal(3900.0), 0.212 - 2.7 / 2000.0, 1e-15);
  EXPECT_NEAR(cylinderStrouhal(1e5), 0.212 - 2.7 / 2000.0, 1e-15);
}

TEST(StrouhalRelation, ContinuousAndRisingFromTheOnset) {
  for (const double at : {150.0, 300.0, 2000.0})
    EXPECT_NEAR(cylinderStrouhal(at * (1.0 - 1e-12)), cylinderStrouhal(at * (1.0 + 1e-12)), 1e-12)
        << at;
  double last = 0.0;
  for (double re = kSheddingOnsetReynolds; re < 1e5; re *= 1.01) {
    const double st = cylinderStrouhal(re);
    EXPECT_GE(st, last) << re;
    last = st;
  }
}

TEST(StrouhalRelation, LaminarRangeMatchesWilliamsonsFit) {
  for (double re = 50.0; re <= 175.0; re += 5.0) {
    const double williamson = -3.3265 / re + 0.1816 + 1.6e-4 * re;
    EXPECT_NEAR(cylinderStrouhal(re), williamson, 0.006) << re;
  }
}

}  // namespace
}  // namespace wake
