// A 3-vector of floats: the pair loops' coordinates under discretisation.precision "float"
// (core/sph_parameters.h, Precision). Only the arithmetic those loops need; the particle state
// itself stays in Vec3 (double), and float copies are made per stage (core/float_mirror.h).
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace wake {

struct Vec3f {
  float x = 0, y = 0, z = 0;

  constexpr Vec3f& operator+=(const Vec3f& o) {
    x += o.x, y += o.y, z += o.z;
    return *this;
  }
  constexpr Vec3f& operator-=(const Vec3f& o) {
    x -= o.x, y -= o.y, z -= o.z;
    return *this;
  }
};

constexpr Vec3f operator-(Vec3f a, const Vec3f& b) {
  return a -= b;
}
constexpr Vec3f operator*(const Vec3f& a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
constexpr float dot(const Vec3f& a, const Vec3f& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr float squaredNorm(const Vec3f& a) {
  return dot(a, a);
}
inline float norm(const Vec3f& a) {
  return std::sqrt(dot(a, a));
}

// Each component rounded to the nearest float.
constexpr Vec3f toFloat(const Vec3& a) {
  return {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z)};
}
constexpr Vec3 toDouble(const Vec3f& a) {
  return {a.x, a.y, a.z};
}

static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f must be three packed floats");

}  // namespace wake
