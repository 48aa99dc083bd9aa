// Hand-built lattice blocks of liquid for the turbulence operators' closed-form tests: spacing
// s = 0.05 m, h = 2 s (the shipped scenes' ratio), V_j = s^3, at rest density, no boundary.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>

#include "core/simulation_state.h"

namespace wake {

constexpr double kS = 0.05, kH = 0.1;

// Lattice points ((i + 1/2) s, (j + 1/2) s, (k + 1/2) s), i, j in [-n, n), k in [-nz, nz), at rest
// density, velocity v(x), neighbour lists built; no boundary.
inline std::unique_ptr<SimulationState> lattice(int n, int nz, const std::function<Vec3(Vec3)>& v) {
  SphParameters sph;
  sph.support_radius = kH;
  sph.spacing = kS;
  const double e = (n + 2) * kS;
  const Domain box{{-e, -e, -e}, {e, e, e}};
  auto s = std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
  const double rho0 = sph.rest_density;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int k = -nz; k < nz; ++k) {
        const Vec3 x{(i + 0.5) * kS, (j + 0.5) * kS, (k + 0.5) * kS};
        s->liquid.add(x, v(x), rho0 * kS * kS * kS, rho0,
                      static_cast<std::uint32_t>(s->liquid.size()));
      }
  s->liquid_grid.build(s->liquid.position);
  s->liquid_grid.query(s->liquid.position, s->liquid_neighbours);
  return s;
}

// At least `margin` inside the block's faces.
inline bool inside(const Vec3& x, int n, int nz, double margin) {
  const double e = n * kS - margin, ez = nz * kS - margin;
  return std::abs(x.x) < e && std::abs(x.y) < e && std::abs(x.z) < ez;
}

// c = (1/3) trace sum_j V_j gradW_ij (x_j - x_i) for the cubic spline at h = 2 s, summed over the
// lattice directly: the lattice's quadrature of the identity (exactly 1 in the continuum).
inline double latticeIdentity(const SimulationState& s) {
  double trace = 0.0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        const Vec3 d{i * kS, j * kS, k * kS};  // x_j - x_i
        trace += -kS * kS * kS * s.kernel.derivativeOverR(norm(d)) * squaredNorm(d);
      }
  return trace / 3.0;
}

}  // namespace wake
