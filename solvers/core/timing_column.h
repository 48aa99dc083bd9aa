// The columns of the paper's Table 1: every stage's time is charged to exactly one of them.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace wake {

enum class TimingColumn : std::size_t {
  kSphSolver = 0,
  kCollisionDetection = 1,
  kTurbulentWakeSynthesis = 2,
  kSurfaceTension = 3,
};

inline constexpr std::size_t kTimingColumnCount = 4;

// Names as used in the HDF5 step table and in the rebuilt Table 1.
inline constexpr std::array<std::string_view, kTimingColumnCount> kTimingColumnNames = {
    "sph_solver", "collision_detection", "turbulent_wake_synthesis", "surface_tension"};

constexpr std::string_view columnName(TimingColumn c) {
  return kTimingColumnNames[static_cast<std::size_t>(c)];
}

}  // namespace wake
