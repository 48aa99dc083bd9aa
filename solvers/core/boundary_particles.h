// Boundary (solid) particles of walls and obstacles, Akinci et al. 2012, as a structure of
// arrays. Index b is one boundary particle; body[b] names the rigid body it belongs to.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace wake {

struct BoundaryParticles {
  std::vector<Vec3> position;  // m
  std::vector<Vec3> velocity;  // m/s, the rigid body's velocity at the particle
  std::vector<Vec3> normal;    // unit outward normal of the solid surface
  std::vector<double> volume;  // m^3, V_b = 1 / sum_k W_bk over boundary neighbours k
  // m^3; > 0 replaces Akinci's estimate by a known volume: a wall of >= 2 lattice layers that
  // continues the liquid's lattice has V_b = s^3 exactly, where 1 / sum_k W_bk over-weights the
  // face layer by ~18 % (only half its support holds boundary particles) and makes the first
  // liquid layer 2.6 % too dense. 0 = Akinci's estimate (single-layer mesh samples).
  std::vector<double> known_volume;
  std::vector<double> psi;          // kg, Psi_b = rho0 V_b (Akinci 2012, Eq. 5)
  std::vector<std::uint16_t> body;  // 0 = static tank walls, 1.. = obstacles in scene order
  // m; the obstacle's width across the flow in the horizontal section through b (Eq. 4's L_i);
  // 0 for tank walls.
  std::vector<double> characteristic_length;
  // Ghost boundary pressure (sph/boundary_pressure.h): kappa_b (dimensionless, set once when
  // the scene is built) scales the liquid's share of b's kernel sum to b's density rho_b
  // (kg/m^3); p_b (Pa) is Tait's pressure of rho_b, clamped at 0. Both are recomputed per step.
  std::vector<double> fill_scale;
  std::vector<double> density;
  std::vector<double> pressure;

  std::size_t size() const { return position.size(); }

  void add(const Vec3& x, const Vec3& n, std::uint16_t body_index, double known_v = 0.0) {
    position.push_back(x);
    velocity.push_back({});
    normal.push_back(n);
    volume.push_back(0.0);
    known_volume.push_back(known_v);
    psi.push_back(0.0);
    body.push_back(body_index);
    characteristic_length.push_back(0.0);
    fill_scale.push_back(0.0);
    density.push_back(0.0);
    pressure.push_back(0.0);
  }
};

}  // namespace wake
