// Time-step bounds of WCSPH (Becker & Teschner 2007, Sec. 6; Monaghan 1992):
// CFL dt <= lambda h / (c + v_max) and force dt <= 0.25 sqrt(h / a_max). Adaptive mode takes the
// smaller bound (capped by max_dt); fixed mode keeps its dt and throws TimeStepViolation when it
// exceeds a bound. Run after all accelerations of the step are known. Sets state.dt and stats.
#pragma once

#include <stdexcept>

namespace wake {
struct SimulationState;

class TimeStepViolation : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void chooseTimeStep(SimulationState& state);

}  // namespace wake
