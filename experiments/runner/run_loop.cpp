#include "runner/run_loop.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/fault_check.h"
#include "runner/checkpoint.h"
#include "runner/progress_line.h"
#include "sph/time_step_control.h"

namespace wake {
namespace {

StepRecord recordOf(const Simulation& sim) {
  const SimulationState& s = sim.state();
  const StepTimes& t = sim.lastTimes();
  StepRecord r;
  r.step = s.step;
  r.time = s.time;
  r.dt = s.dt;
  r.column_ms = t.column_ms;
  r.total_ms = t.total_ms;
  r.stage_ms = t.stage_ms;
  r.liquid_count = s.liquid.size();
  r.max_speed = s.stats.max_speed;
  r.max_density_ratio = s.stats.max_density_ratio;
  r.dt_cfl = s.stats.dt_cfl;
  r.dt_force = s.stats.dt_force;
  for (const StepCounter& c : s.fields.counters()) r.counters.push_back(c.value(s));
  return r;
}

bool finished(const SimulationState& s, const RunLimits& limits) {
  if (limits.steps > 0) return s.step >= limits.steps;
  // A step may land a hair before end_time through rounding: accept 1e-9 s of slack.
  return s.time >= limits.end_time - 1e-9;
}

// The first frame time after `time`, advancing `next_output` by whole intervals. An interval far
// below the step would take one addition per interval: the whole intervals short of the target
// are added in one jump, so this takes at most a few additions whatever the interval (and the
// same additions as one at a time when the interval is at least the step, the usual case).
double nextFrameTime(double next_output, double time, double interval) {
  const double target = time + 1e-12;
  if (next_output > target) return next_output;
  // An interval that rounds away next to the target would never get past it: frame every step.
  if (!(target + interval > target)) return std::nextafter(target, INFINITY);
  const double skip = std::floor((target - next_output) / interval);
  if (skip > 2.0) next_output += (skip - 2.0) * interval;
  while (next_output <= target) next_output += interval;
  return next_output;
}

// The run stops on an error: the file says so with the reason before the error goes on.
void markFailed(Hdf5Output& out, const std::string& reason) {
  try {
    out.setStatus("failed", reason);
  } catch (...) {
    // The file itself is what failed; the caller reports the error.
  }
}

template <class Checkpointer>
void stepUntilDone(Simulation& sim, Hdf5Output& out, const RunLimits& limits,
                   const std::atomic<bool>* stop_requested, ProgressLine& progress,
                   RunResult& result, double& next_output, const Checkpointer& checkpoint) {
  using Clock = std::chrono::steady_clock;
  SimulationState& state = sim.state();
  while (!finished(state, limits)) {
    if (stop_requested && stop_requested->load()) {
      result.status = RunStatus::kInterrupted;
      result.message = "stopped by a signal at step " + std::to_string(state.step);
      out.writeFrame(sim);  // the current state is good: keep it
      if (limits.checkpoint_every > 0) checkpoint();
      break;
    }
    try {
      sim.step();
    } catch (const SimulationFault& e) {
      result.status = RunStatus::kFault;
      result.message = e.what();
    } catch (const TimeStepViolation& e) {
      result.status = RunStatus::kFault;
      result.message = e.what();
    }
    if (result.status == RunStatus::kFault) break;  // the last good frame stays the last frame
    StepRecord record = recordOf(sim);
    if (state.time >= next_output - 1e-12 || finished(state, limits)) {
      const auto t0 = Clock::now();
      out.writeFrame(sim);
      record.output_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      next_output = nextFrameTime(next_output, state.time, limits.output_interval);
    }
    out.appendStep(record);
    if (limits.checkpoint_every > 0 && state.step % limits.checkpoint_every == 0) checkpoint();
    progress.update(state.step, state.time, record.total_ms);
  }
}

}  // namespace

std::string statusName(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kFault:
      return "fault";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

RunResult runSimulation(Simulation& sim, Hdf5Output& out, const RunLimits& limits,
                        const std::atomic<bool>* stop_requested) {
  SimulationState& state = sim.state();
  ProgressLine progress(stderr, limits.progress, limits.steps, limits.end_time);
  RunResult result;
  const std::int64_t first_step = state.step;
  double next_output =
      limits.next_output > 0.0 ? limits.next_output : state.time + limits.output_interval;
  // The step rows go to the file first, so the output holds every row up to the checkpoint.
  auto checkpoint = [&] {
    out.flush();
    writeCheckpoint(limits.checkpoint_path,
                    makeCheckpoint(sim, limits.output_interval, next_output));
  };
  try {
    if (out.frameCount() == 0) out.writeFrame(sim);
    stepUntilDone(sim, out, limits, stop_requested, progress, result, next_output, checkpoint);
  } catch (const std::exception& e) {
    progress.finish();
    markFailed(out, e.what());
    throw;
  }
  progress.finish();
  result.steps = state.step - first_step;
  result.frames = out.frameCount();
  out.setStatus(statusName(result.status), result.message);
  return result;
}

}  // namespace wake
