// Liquid sampled with rest density and its neighbour lists built, the input of the surface
// tension operator tests: on a cubic lattice (a block or a ball, whose surface is a staircase),
// or on concentric spherical shells (a ball with a smooth surface).
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "core/simulation_state.h"

namespace wake::test {

// Lattice points (i + 1/2) s, i in [-n, n), for which `keep` holds; spacing s = h/2, h = 0.1 m,
// mass rho0 s^3 and density rho0 (so V_j = s^3).
inline std::unique_ptr<SimulationState> emptyState(double extent) {
  SphParameters sph;
  sph.support_radius = 0.1;
  sph.spacing = 0.05;
  const Domain box{{-extent, -extent, -extent}, {extent, extent, extent}};
  return std::make_unique<SimulationState>(sph, TimeStepParameters{}, box, box);
}

inline void addParticle(SimulationState& state, const Vec3& x) {
  const double s = state.sph.spacing, rho0 = state.sph.rest_density;
  state.liquid.add(x, {}, rho0 * s * s * s, rho0, static_cast<std::uint32_t>(state.liquid.size()));
}

inline void buildNeighbours(SimulationState& state) {
  state.liquid_grid.build(state.liquid.position);
  state.liquid_grid.query(state.liquid.position, state.liquid_neighbours);
}

inline std::unique_ptr<SimulationState> latticeState(int n, const std::function<bool(Vec3)>& keep) {
  auto state = emptyState((n + 2) * 0.05);
  const double s = state->sph.spacing;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int k = -n; k < n; ++k) {
        const Vec3 x{(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s};
        if (keep(x)) addParticle(*state, x);
      }
  buildNeighbours(*state);
  return state;
}

// A ball of radius R: shells at R - (k + 1/2) s, each with round(4 pi r^2 / s^2) points on a
// Fibonacci spiral (turned from shell to shell), and one particle at the centre.
inline std::unique_ptr<SimulationState> shellBallState(double radius) {
  auto state = emptyState(radius + 0.2);
  const double s = state->sph.spacing, golden = std::numbers::pi * (1.0 + std::sqrt(5.0));
  for (int k = 0;; ++k) {
    const double r = radius - (k + 0.5) * s;
    if (r <= 0.3 * s) break;
    const int m =
        std::max(1, static_cast<int>(std::lround(4.0 * std::numbers::pi * r * r / (s * s))));
    for (int i = 0; i < m; ++i) {
      const double t = (i + 0.5) / m, polar = std::acos(1.0 - 2.0 * t);
      const double azimuth = golden * (i + 0.5) + 0.7 * k;
      addParticle(*state, Vec3{std::sin(polar) * std::cos(azimuth),
                               std::sin(polar) * std::sin(azimuth), std::cos(polar)} *
                              r);
    }
  }
  addParticle(*state, {});
  buildNeighbours(*state);
  return state;
}

}  // namespace wake::test
