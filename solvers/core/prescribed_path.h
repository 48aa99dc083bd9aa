// A prescribed rigid translation of an obstacle over time: at rest, constant velocity, or a
// piecewise-linear path through (time, offset) waypoints, held at its last offset afterwards.
// Offsets are displacements from the obstacle's placed position at t = 0, in m; times in s.
#pragma once

#include <vector>

#include "core/vec3.h"

namespace wake {

class PrescribedPath {
 public:
  struct Waypoint {
    double time;  // s, strictly increasing
    Vec3 offset;  // m
  };

  static PrescribedPath rest() { return PrescribedPath({}, {}); }
  static PrescribedPath constantVelocity(const Vec3& v) { return PrescribedPath(v, {}); }
  // Throws std::invalid_argument unless there are >= 2 waypoints with increasing times.
  static PrescribedPath piecewiseLinear(std::vector<Waypoint> waypoints);

  Vec3 offset(double t) const;    // m
  Vec3 velocity(double t) const;  // m/s, the slope of the segment containing t
  bool moves() const { return !waypoints_.empty() || squaredNorm(velocity_) > 0.0; }

 private:
  PrescribedPath(const Vec3& v, std::vector<Waypoint> w) : velocity_(v), waypoints_(std::move(w)) {}
  Vec3 velocity_;
  std::vector<Waypoint> waypoints_;
};

}  // namespace wake
