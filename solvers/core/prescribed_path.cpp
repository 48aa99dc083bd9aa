#include "core/prescribed_path.h"

#include <stdexcept>

namespace wake {

PrescribedPath PrescribedPath::piecewiseLinear(std::vector<Waypoint> waypoints) {
  if (waypoints.size() < 2) throw std::invalid_argument("a path needs at least 2 waypoints");
  for (std::size_t k = 1; k < waypoints.size(); ++k)
    if (!(waypoints[k].time > waypoints[k - 1].time))
      throw std::invalid_argument("path waypoint times must increase strictly");
  return PrescribedPath({}, std::move(waypoints));
}

Vec3 PrescribedPath::offset(double t) const {
  if (waypoints_.empty()) return velocity_ * t;
  if (t <= waypoints_.front().time) return waypoints_.front().offset;
  for (std::size_t k = 1; k < waypoints_.size(); ++k) {
    const Waypoint &a = waypoints_[k - 1], &b = waypoints_[k];
    if (t <= b.time) return a.offset + (b.offset - a.offset) * ((t - a.time) / (b.time - a.time));
  }
  return waypoints_.back().offset;
}

Vec3 PrescribedPath::velocity(double t) const {
  if (waypoints_.empty()) return velocity_;
  if (t < waypoints_.front().time) return {};
  for (std::size_t k = 1; k < waypoints_.size(); ++k) {
    const Waypoint &a = waypoints_[k - 1], &b = waypoints_[k];
    if (t < b.time) return (b.offset - a.offset) / (b.time - a.time);
  }
  return {};
}

}  // namespace wake
