// The experiment loop shared by wake-run and the Python module: step the simulation until the
// requested number of steps or simulated time, write frames at the output interval and one row
// per step, and stop cleanly on a fault or a stop request (SIGINT/SIGTERM in wake-run).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "runner/hdf5_output.h"
#include "runner/simulation.h"

namespace wake {

struct RunLimits {
  std::int64_t steps = 0;      // > 0: stop after this many steps (takes precedence)
  double end_time = 0.0;       // > 0: stop once simulated time reaches this, s
  double output_interval = 0;  // s of simulated time between frames
  bool progress = false;       // a progress line on stderr if it is a terminal
  // > 0: the simulated time of the first frame after the start, instead of now + interval (a
  // resumed run keeps the interrupted run's frame times).
  double next_output = 0.0;
  // > 0: write a checkpoint to checkpoint_path after every this many steps (step % N == 0) and
  // when a stop is requested.
  std::int64_t checkpoint_every = 0;
  std::string checkpoint_path;
};

enum class RunStatus { kCompleted, kFault, kInterrupted };

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  std::string message;  // the fault diagnostic, or why the run stopped
  std::int64_t steps = 0;
  int frames = 0;
};

std::string statusName(RunStatus s);

// stop_requested may be null. The output gets its status and message before this returns.
RunResult runSimulation(Simulation& sim, Hdf5Output& out, const RunLimits& limits,
                        const std::atomic<bool>* stop_requested);

}  // namespace wake
