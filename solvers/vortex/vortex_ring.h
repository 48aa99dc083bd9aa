// A circular vortex ring sampled as a closed polygon, and the shape measures used to follow it.
// The ring lies in the plane z = centre.z with N nodes on the circle of radius R, numbered
// counter-clockwise seen from +z: with Gamma > 0 it induces +z velocity through its centre and
// travels towards +z. Units: m, m^2/s.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/vec3.h"

namespace wake {

// N >= 3 nodes p_k = centre + R (cos(2 pi k / N + phase), sin(2 pi k / N + phase), 0).
std::vector<Vec3> sampleRing(const Vec3& centre, double radius, std::size_t node_count,
                             double phase = 0.0);

struct RingShape {
  Vec3 centroid;       // mean node position, m
  double mean_radius;  // mean node distance from the centroid, m
  double min_radius;   // smallest and largest node distance from the centroid, m
  double max_radius;
};

// Shape of a closed polygon of nodes (any orientation); `nodes` must not be empty.
RingShape measureRing(std::span<const Vec3> nodes);

}  // namespace wake
