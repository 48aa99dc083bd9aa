#include "synthesis/strouhal_relation.h"

#include <algorithm>
#include <cmath>

namespace wake {

namespace {

// Roshko 1954's two fits, each St = 0.212 - a / Re.
double laminarFit(double re) {
  return 0.212 - 4.5 / re;
}
double irregularFit(double re) {
  return 0.212 - 2.7 / re;
}

constexpr double kLaminarEnd = 150.0, kIrregularStart = 300.0, kIrregularEnd = 2000.0;

}  // namespace

double cylinderStrouhal(double reynolds) {
  if (!(reynolds >= kSheddingOnsetReynolds)) return 0.0;  // also NaN
  if (reynolds <= kLaminarEnd) return laminarFit(reynolds);
  if (reynolds < kIrregularStart) {
    const double q = (reynolds - kLaminarEnd) / (kIrregularStart - kLaminarEnd);
    return (1.0 - q) * laminarFit(kLaminarEnd) + q * irregularFit(kIrregularStart);
  }
  return irregularFit(std::min(reynolds, kIrregularEnd));
}

}  // namespace wake
