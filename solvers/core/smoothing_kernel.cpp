#include "core/smoothing_kernel.h"

#include <cmath>

namespace wake {

double latticeDensitySum(const SmoothingKernel& kernel, double spacing) {
  // Every lattice point within the support: |k| s < h, so |k_i| <= h / s per axis.
  const int n = static_cast<int>(std::ceil(kernel.supportRadius() / spacing));
  double sum = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k)
        sum += kernel.value(spacing * std::sqrt(static_cast<double>(i * i + j * j + k * k)));
  return sum * spacing * spacing * spacing;
}

}  // namespace wake
