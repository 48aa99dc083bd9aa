#include "core/sph_parameters.h"

namespace wake {

double liquidParticleMass(const SphParameters& sph) {
  const double s = sph.spacing;
  return sph.rest_density * s * s * s /
         latticeDensitySum(SmoothingKernel(sph.support_radius, sph.kernel_shape), s);
}

}  // namespace wake
