// Cubic spline kernel (Monaghan 1992) in 3D with compact support radius h: W(r) = 0 for r >= h.
// A value object: it holds its own h, so two kernels of different radii can coexist.
// Units: h in m, W in 1/m^3, gradW in 1/m^4.
#pragma once

#include <numbers>

#include "core/vec3.h"

namespace wake {

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double support_radius)
      : h_(support_radius),
        inv_h_(1.0 / support_radius),
        sigma_(8.0 / (std::numbers::pi * support_radius * support_radius * support_radius)) {}

  double supportRadius() const { return h_; }

  // W(r) with q = r/h: sigma (6q^3 - 6q^2 + 1) for q <= 1/2, 2 sigma (1-q)^3 for q <= 1.
  // Both pieces are evaluated and one is selected, so the pair loops stay free of branches
  // whose outcome changes from pair to pair.
  double value(double r) const {
    const double q = r * inv_h_;
    const double t = 1.0 - q;
    const double inner = sigma_ * (6.0 * q * q * (q - 1.0) + 1.0);
    const double outer = 2.0 * sigma_ * t * t * t;
    const double w = q <= 0.5 ? inner : outer;
    return q >= 1.0 ? 0.0 : w;
  }

  // dW/dr divided by r, so that gradW(x_ij) = x_ij * derivativeOverR(|x_ij|); finite at r = 0
  // (the outer piece's division by q = 0 is computed but not selected).
  double derivativeOverR(double r) const {
    const double q = r * inv_h_;
    const double scale = sigma_ * inv_h_ * inv_h_;
    const double t = 1.0 - q;
    const double inner = scale * (18.0 * q - 12.0);
    const double outer = -6.0 * scale * t * t / q;
    return q <= 0.5 ? inner : (q < 1.0 ? outer : 0.0);
  }

  // derivativeOverR(r) as num / den (den > 0), for pair loops that fold this division into one
  // they need anyway.
  struct Fraction {
    double num, den;
  };
  Fraction derivativeOverRFraction(double r) const {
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
};

}  // namespace wake
