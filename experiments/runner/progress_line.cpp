#include "runner/progress_line.h"

#include <unistd.h>

#include <algorithm>

namespace wake {

ProgressLine::ProgressLine(std::FILE* stream, bool enabled, std::int64_t total_steps,
                           double end_time)
    : stream_(stream),
      enabled_(enabled && isatty(fileno(stream))),
      total_steps_(total_steps),
      end_time_(end_time),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressLine::update(std::int64_t step, double time, double step_ms) {
  smoothed_ms_ = smoothed_ms_ == 0.0 ? step_ms : 0.9 * smoothed_ms_ + 0.1 * step_ms;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < std::chrono::milliseconds(200)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  double fraction = 0.0;
  if (total_steps_ > 0)
    fraction = static_cast<double>(step) / static_cast<double>(total_steps_);
  else if (end_time_ > 0.0)
    fraction = time / end_time_;
  fraction = std::clamp(fraction, 1e-9, 1.0);
  const double eta = elapsed * (1.0 - fraction) / fraction;
  std::fprintf(stream_, "\rstep %lld  t = %.4f s  %.2f ms/step  %3.0f %%  ETA %.0f s   ",
               static_cast<long long>(step), time, smoothed_ms_, 100.0 * fraction, eta);
  std::fflush(stream_);
}

void ProgressLine::finish() {
  if (enabled_) std::fprintf(stream_, "\n");
}

}  // namespace wake
