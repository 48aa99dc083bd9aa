// Barnes-Hut tree summation of regularised vortex elements (filament segments under Eq. 10 or
// its exact-segment integral, vortex blobs): the far field of a cluster of elements is replaced by
// its Taylor expansion about the cluster centre to second order (monopole, dipole, quadrupole of
// the vector strengths), the near field is summed directly. Internal to wake_vortex; callers use
// BiotSavartOptions::opening_angle (biot_savart.h) or blobInducedVelocity's opening_angle.
//
// Far field of one element of strength alpha at y (alpha = coef t, element_tiles.h):
//   u(x) = alpha x K(x - y),  K(R) = R / (|R|^2 + delta^2)^(3/2) = -grad (|R|^2 + delta^2)^(-1/2).
// With R = x - c and s = y - c, K(R - s) = K - (s.grad) K + 1/2 (s s : grad grad) K + O(|s|^3),
// so a cell needs M0 = sum alpha, M1 = sum alpha (x) s and M2 = sum alpha (x) s (x) s. A straight
// segment y + sigma t, sigma in [-1/2, 1/2], integrated exactly, adds alpha (x) t (x) t / 12 to
// M2 (its sigma-moment of order 2) and nothing to M1. The regularised kernel is expanded as it
// is (delta enters the derivatives), with the cell's delta^2 the |alpha|-weighted mean of its
// elements'. That is exact when all share one core radius (the wake stages give every filament
// the scene's core_radius); with mixed radii it adds an error of about
// 1.5 |delta_j^2 - mean delta^2| / d^2 that theta does not control.
//
// Acceptance: a cell of radius r_c (a bound on |y - c| + |t| / 2 over its elements, t = 0 for
// points and midpoint-rule segments) is expanded for a tile of target points when
// r_c < theta * d, d the distance from c to the tile's bounding box; the truncation error of one
// cell's contribution is then O(theta^3) of sum |alpha| / d^2. Relative to a weak field the error
// can be larger: a cell holding a whole closed filament has M0 = 0 and a dipole field, against
// which the error is O(theta^2) (the worst case is measured in tests/vortex/vortex_tree_test.cpp).
// theta = 0 accepts nothing and sums every element directly. Targets are sorted by Morton code and
// grouped into tiles of 64; every point of a tile sees the same cells in the same order, so the
// result is bit-identical for any thread count.
#pragma once

#include <span>

#include "core/vec3.h"
#include "vortex/element_tiles.h"
#include "vortex/summation_workspace.h"

namespace wake::detail {

struct TreeSummationOptions {
  bool exact_segment = false;  // elements are straight segments integrated exactly (anchor p_j)
  double opening_angle = 0.5;  // theta, in [0, 1)
  int threads = 0;             // OpenMP threads; 0 uses the OpenMP default
  SummationWorkspace* workspace = nullptr;  // reused memory; null allocates for this call
};

// Writes into velocities[i] (m/s) the velocity induced at points[i] (m) by the elements; both
// spans hold M entries. Overwrites, does not add. Throws std::invalid_argument on a size mismatch
// or an opening angle outside [0, 1).
void treeSummation(std::span<const PackedSegment> elements, std::span<const Vec3> points,
                   std::span<Vec3> velocities, const TreeSummationOptions& options);

}  // namespace wake::detail
