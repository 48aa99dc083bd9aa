// A 3 x 3 matrix of doubles, row-major, with the few operations the vortex particle method needs
// (velocity gradients, the renormalisation matrix of the corrected SPH gradient, matrix
// exponentials for vortex stretching). Units are those of the quantity stored.
#pragma once

#include <array>
#include <cmath>

#include "core/vec3.h"

namespace wake {

struct Mat3 {
  std::array<double, 9> a{};  // a[3 * row + col]

  constexpr double& operator()(int row, int col) { return a[3 * row + col]; }
  constexpr double operator()(int row, int col) const { return a[3 * row + col]; }

  static constexpr Mat3 identity() { return {{1, 0, 0, 0, 1, 0, 0, 0, 1}}; }

  constexpr Mat3& operator+=(const Mat3& o) {
    for (int i = 0; i < 9; ++i) a[i] += o.a[i];
    return *this;
  }
  constexpr Mat3& operator*=(double s) {
    for (double& v : a) v *= s;
    return *this;
  }
};

constexpr Mat3 operator+(Mat3 m, const Mat3& o) {
  return m += o;
}
constexpr Mat3 operator*(Mat3 m, double s) {
  return m *= s;
}
constexpr Mat3 operator*(double s, Mat3 m) {
  return m *= s;
}

constexpr Vec3 operator*(const Mat3& m, const Vec3& v) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z,
          m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

constexpr Mat3 operator*(const Mat3& l, const Mat3& r) {
  Mat3 p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p(i, j) = l(i, 0) * r(0, j) + l(i, 1) * r(1, j) + l(i, 2) * r(2, j);
  return p;
}

// (u (x) v)_ij = u_i v_j.
constexpr Mat3 outer(const Vec3& u, const Vec3& v) {
  return {{u.x * v.x, u.x * v.y, u.x * v.z, u.y * v.x, u.y * v.y, u.y * v.z, u.z * v.x, u.z * v.y,
           u.z * v.z}};
}

constexpr double determinant(const Mat3& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

// The transposed cofactor matrix: m * adjugate(m) = det(m) I, so inverse = adjugate / det.
constexpr Mat3 adjugate(const Mat3& m) {
  return {{m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1), m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2),
           m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1), m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2),
           m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0), m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2),
           m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0), m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1),
           m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0)}};
}

inline double frobeniusNorm(const Mat3& m) {
  double s = 0.0;
  for (double v : m.a) s += v * v;
  return std::sqrt(s);
}

}  // namespace wake
