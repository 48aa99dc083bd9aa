// One simulation of one scene with one variant: the state, the variant's pipeline and the
// timings of the last step. The command-line runner and the Python module both drive this.
#pragma once

#include <memory>
#include <string>

#include "core/pipeline.h"
#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "runner/scene_config.h"
#include "sph/start_relaxation.h"
#include "variants/variant_registry.h"

namespace wake {

class Simulation {
 public:
  // Builds the initial state from `scene` and the pipeline of `variant` (throws
  // std::invalid_argument for an unknown variant). threads > 0 sets OpenMP's thread count for
  // the process; 0 leaves it as it is. settle_start: run the scene's time.relaxation_time
  // (false when a checkpoint will overwrite the state anyway).
  Simulation(SceneConfig scene, const std::string& variant, const VariantRegistry& registry,
             int threads = 0, bool settle_start = true);

  // Runs the pipeline once. Throws SimulationFault or TimeStepViolation on a detected fault;
  // the state then holds the faulty step's values.
  void step();

  SimulationState& state() { return *state_; }
  const SimulationState& state() const { return *state_; }
  const Pipeline& pipeline() const { return pipeline_; }
  const StepTimes& lastTimes() const { return last_times_; }
  const SceneConfig& scene() const { return scene_; }
  const std::string& variant() const { return variant_; }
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
  int threads_;
  std::unique_ptr<SimulationState> state_;
  std::vector<ObstacleGeometry> obstacles_;
  Pipeline pipeline_;
  StepTimes last_times_;
  StartRelaxationReport relaxation_;
};

}  // namespace wake
