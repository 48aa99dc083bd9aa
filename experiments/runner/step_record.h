// One row of the output's per-step table.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/timing_column.h"

namespace wake {

struct StepRecord {
  std::int64_t step = 0;                               // 1-based index of the completed step
  double time = 0.0;                                   // s, simulated time after the step
  double dt = 0.0;                                     // s
  std::array<double, kTimingColumnCount> column_ms{};  // Table 1 columns, wall-clock ms
  double total_ms = 0.0;                               // sum of the columns
  double output_ms = 0.0;        // ms spent writing output after this step (0 when no frame)
  std::vector<double> stage_ms;  // per pipeline stage
  std::uint64_t liquid_count = 0;
  double max_speed = 0.0;          // m/s
  double max_density_ratio = 0.0;  // max rho / rho0
  double dt_cfl = 0.0;             // s
  double dt_force = 0.0;           // s
  // The variant's declared step counters (SimulationState::fields, core/field_table.h), in
  // declaration order.
  std::vector<double> counters;
};

}  // namespace wake
