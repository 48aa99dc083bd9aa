// Physical and numerical parameters of the WCSPH solver (Becker & Teschner 2007; Akinci 2012).
// SI units. Every field is written to the output file; the scene loader validates ranges.
#pragma once

#include "core/vec3.h"

namespace wake {

struct SphParameters {
  double rest_density = 1000.0;            // rho0, kg/m^3
  Vec3 gravity{0.0, 0.0, -9.81};           // m/s^2 (z is up)
  double speed_of_sound = 30.0;            // c, m/s; Tait stiffness B = rho0 c^2 / 7
  double tait_exponent = 7.0;              // gamma of the Tait equation
  double viscosity_alpha = 0.05;           // Monaghan artificial viscosity between liquid particles
  double boundary_viscosity_alpha = 0.05;  // same form against boundary particles (friction)
  bool clamp_negative_pressure = true;     // p = max(p, 0): no tensile pull at the free surface
  double support_radius = 0.1;             // h, m: the kernel is zero at r >= h
  double spacing = 0.05;                   // initial particle spacing, m (h/2 gives ~33 neighbours)
  double dynamic_viscosity = 1.0;          // mu, Pa s: only used in the Reynolds number (Eq. 4)
};

struct TimeStepParameters {
  bool adaptive = true;        // false: fixed dt, and a violated bound stops the run
  double fixed_dt = 1e-4;      // s, used when adaptive is false
  double cfl = 0.4;            // lambda in dt <= lambda h / (c + v_max)
  double force_factor = 0.25;  // dt <= force_factor sqrt(h / |a_max|)
  double max_dt = 1e-3;        // s, upper limit of an adaptive step
};

}  // namespace wake
