// The SPH smoothing kernel in 3D with compact support radius h: W(r) = 0 for r >= h.
// Two shapes, chosen per scene (discretisation.kernel):
// - cubic spline (Monaghan 1992), the default;
// - Wendland C2 (Wendland 1995; in 3D as in Dehnen & Aly 2012, Table 1), whose Fourier
//   transform is positive at every wave number, so particles at rest do not clump in pairs
//   (the pairing instability, Dehnen & Aly 2012 Sec. 3). Measured here: a resting tank at zero
//   viscosity keeps a fraction of the cubic spline's particle noise (docs/robustness.md).
// A value object: it holds its own h and shape, so two kernels can coexist. Every pair loop
// reads it through value / derivativeOverR; the shape is one predictable branch per call.
// Units: h in m, W in 1/m^3, gradW in 1/m^4.
#pragma once

#include <numbers>

#include "core/vec3.h"

namespace wake {

enum class KernelShape { kCubicSpline, kWendlandC2 };

class SmoothingKernel {
 public:
  explicit SmoothingKernel(double support_radius, KernelShape shape = KernelShape::kCubicSpline)
      : h_(support_radius),
        inv_h_(1.0 / support_radius),
        sigma_((shape == KernelShape::kWendlandC2 ? 21.0 / 2.0 : 8.0) /
               (std::numbers::pi * support_radius * support_radius * support_radius)),
        shape_(shape) {}

  double supportRadius() const { return h_; }
  KernelShape shape() const { return shape_; }

  // q = r/h. Cubic spline: sigma (6q^3 - 6q^2 + 1) for q <= 1/2, 2 sigma (1-q)^3 for q <= 1,
  // sigma = 8 / (pi h^3). Wendland C2: sigma (1-q)^4 (1 + 4q), sigma = 21 / (2 pi h^3).
  // The spline's two pieces are both evaluated and one is selected, so the pair loops stay free
  // of branches whose outcome changes from pair to pair.
  double value(double r) const {
    const double q = r * inv_h_;
    const double t = 1.0 - q;
    if (shape_ == KernelShape::kWendlandC2) {
      const double s = q >= 1.0 ? 0.0 : t;  // a NaN r stays NaN, as in the spline
      return sigma_ * (s * s) * (s * s) * (1.0 + 4.0 * q);
    }
    const double inner = sigma_ * (6.0 * q * q * (q - 1.0) + 1.0);
    const double outer = 2.0 * sigma_ * t * t * t;
    const double w = q <= 0.5 ? inner : outer;
    return q >= 1.0 ? 0.0 : w;
  }

  // dW/dr divided by r, so that gradW(x_ij) = x_ij * derivativeOverR(|x_ij|); finite at r = 0
  // (the spline's outer piece's division by q = 0 is computed but not selected).
  // Wendland C2: dW/dr = -20 sigma q (1-q)^3 / h, so dW/dr / r = -20 sigma (1-q)^3 / h^2.
  double derivativeOverR(double r) const {
    const double q = r * inv_h_;
    const double scale = sigma_ * inv_h_ * inv_h_;
    const double t = 1.0 - q;
    if (shape_ == KernelShape::kWendlandC2) {
      const double s = q >= 1.0 ? 0.0 : t;  // a NaN r stays NaN, as in the spline
      return -20.0 * scale * s * s * s;
    }
    const double inner = scale * (18.0 * q - 12.0);
    const double outer = -6.0 * scale * t * t / q;
    return q <= 0.5 ? inner : (q < 1.0 ? outer : 0.0);
  }

  // derivativeOverR(r) as num / den (den > 0), for pair loops that fold this division into one
  // they need anyway (the Wendland form has no division: den = 1).
  struct Fraction {
    double num, den;
  };
  Fraction derivativeOverRFraction(double r) const {
    if (shape_ == KernelShape::kWendlandC2) return {derivativeOverR(r), 1.0};
    const double q = r * inv_h_;
    const double scale = sigma_ * inv_h_ * inv_h_;
    const double t = 1.0 - q;
    const bool inner = q <= 0.5;
    const double num = inner ? scale * (18.0 * q - 12.0) : -6.0 * scale * t * t;
    return {q < 1.0 || inner ? num : 0.0, inner ? 1.0 : q};
  }

  // Gradient with respect to x_i of W(|x_i - x_j|); xij = x_i - x_j, r = |xij|.
  Vec3 gradient(const Vec3& xij, double r) const { return xij * derivativeOverR(r); }
  Vec3 gradient(const Vec3& xij) const { return gradient(xij, norm(xij)); }

 private:
  double h_;
  double inv_h_;
  double sigma_;
  KernelShape shape_;
};

// sum_k W(|k| s) s^3 over the points k of a cubic lattice of spacing s (dimensionless): the
// summation density of a particle inside a lattice of particles of mass rho0 s^3, over rho0.
// The cubic spline at h = 2 s gives 0.99997; Wendland C2 gives 1.0338 (its larger W(0)), whose
// excess the summation density takes off (sph/summation_density.h).
double latticeDensitySum(const SmoothingKernel& kernel, double spacing);

}  // namespace wake
