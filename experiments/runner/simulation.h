// One simulation of one scene with one variant: the state, the variant's pipeline and the
// timings of the last step. The command-line runner and the Python module both drive this.
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/pipeline.h"
#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "scene/scene_config.h"
#include "sph/start_relaxation.h"
#include "variants/variant_registry.h"

namespace wake {

// The most OpenMP threads a run may ask for (--threads, a checkpoint's thread count): more than
// any machine this runs on has cores, and far from an int's range.
constexpr int kMaxThreads = 1024;

// A stop was requested (SIGINT/SIGTERM) while the start lattice was being settled, before the
// run's first step: there is no state worth keeping yet.
class StartInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  // Builds the initial state from `scene` and the pipeline of `variant` (throws
  // std::invalid_argument for an unknown variant). threads > 0 sets OpenMP's thread count for
  // the process; 0 leaves it as it is. settle_start: run the scene's time.relaxation_time
  // (false when a checkpoint will overwrite the state anyway). The settling checks
  // `stop_requested` (may be null) before each of its steps and throws StartInterrupted once it
  // is set; a settling step below minimumTimeStep throws SimulationFault.
  Simulation(SceneConfig scene, const std::string& variant, const VariantRegistry& registry,
             int threads = 0, bool settle_start = true,
             const std::atomic<bool>* stop_requested = nullptr);

  // Runs the pipeline once. Throws SimulationFault or TimeStepViolation on a detected fault,
  // and SimulationFault when the step does not advance the clock (dt below minimumTimeStep, or
  // time + dt == time), naming the bound that made it so small; the state then holds the
  // faulty step's values.
  void step();

  SimulationState& state() { return *state_; }
  const SimulationState& state() const { return *state_; }
  const Pipeline& pipeline() const { return pipeline_; }
  const StepTimes& lastTimes() const { return last_times_; }
  const SceneConfig& scene() const { return scene_; }
  const std::string& variant() const { return variant_; }
  // What figures and tables call the variant, and the registry's (name, label) of every variant
  // in its order, recorded by the output so that the analysis orders and labels runs by them.
  const std::string& variantLabel() const;
  const std::vector<std::pair<std::string, std::string>>& variantTable() const {
    return variant_table_;
  }
  int threads() const { return threads_; }
  // What the settling of the start lattice did (scene key time.relaxation_time; all 0 if off).
  const StartRelaxationReport& relaxation() const { return relaxation_; }

  // Liquid particles inside any obstacle now (point-in-mesh tests of the moved meshes); a
  // correct boundary keeps this at 0.
  std::size_t liquidInsideObstacles() const;
  bool hasMovingBoundary() const { return !state_->moving_bodies.empty(); }

 private:
  SceneConfig scene_;
  std::string variant_;
  std::vector<std::pair<std::string, std::string>> variant_table_;
  int threads_;
  std::unique_ptr<SimulationState> state_;
  std::vector<ObstacleGeometry> obstacles_;
  Pipeline pipeline_;
  StepTimes last_times_;
  StartRelaxationReport relaxation_;
};

}  // namespace wake
