// One self-overwriting status line on a terminal: step, simulated time, ms/step, ETA.
// Silent when the stream is not a terminal (CI logs stay short).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace wake {

class ProgressLine {
 public:
  // total_steps > 0 or end_time > 0 sets what the ETA is computed against.
  ProgressLine(std::FILE* stream, bool enabled, std::int64_t total_steps, double end_time);
  void update(std::int64_t step, double time, double step_ms);
  void finish();

 private:
  std::FILE* stream_;
  bool enabled_;
  std::int64_t total_steps_;
  double end_time_;
  double smoothed_ms_ = 0.0;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace wake
