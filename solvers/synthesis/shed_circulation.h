// Vorticity and circulation of a filament born at separation point s (paper Eqs. 6-7;
// docs/method_choices.md). Units: m, s, m^3 (V_s), m/s.
#pragma once

#include "core/vec3.h"

namespace wake {

struct ShedVortex {
  Vec3 vorticity;          // omega_s; its direction orients the filament (Eq. 6), 1/s in kPaper
  double circulation = 0;  // Gamma >= 0, m^2/s in kPhysical (m^4/s in the paper's Eq. 7)
};

// Eq. 6 literally: omega_s = Re_s (n_s x v_j) |d_sj| / (W(|d_sj|, h) V_s), with n_s the outward
// normal at s, v_j the velocity relative to the obstacle of j, the liquid particle nearest to s,
// |d_sj| their distance, W the kernel value at that distance and V_s the boundary volume of s.
// Eq. 7: Gamma = scale |omega_s| pi delta^2. kernel_value must be > 0 (|d_sj| < h).
ShedVortex paperShedVortex(double reynolds, const Vec3& normal, const Vec3& relative_velocity,
                           double distance, double kernel_value, double boundary_volume,
                           double core_radius, double scale);

// The largest circulation a filament of core radius delta may carry so that the peak of its
// induced speed, Gamma / (4 pi delta) for a straight Rosenhead-Moore line (at distance delta),
// does not exceed max_core_speed: 4 pi delta max_core_speed, m^2/s.
double coreSpeedCirculation(double core_radius, double max_core_speed);

// The physical mode: a separating boundary layer sheds vorticity at the rate U_e^2 / 2 (its
// vorticity flux, integral of omega u across the layer), so one emission period 1/f carries
// Gamma = U_e^2 / (2 f), U_e the edge speed (the mean liquid speed relative to the obstacle
// within h of s). The direction is that of Eq. 6, n_s x v_bar_s, normalised (|omega| = 1/s).
ShedVortex physicalShedVortex(const Vec3& normal, const Vec3& edge_velocity,
                              double emission_frequency);

}  // namespace wake
