#include "runner/simulation.h"

#include <omp.h>

#include "runner/scene_builder.h"

namespace wake {

Simulation::Simulation(SceneConfig scene, const std::string& variant,
                       const VariantRegistry& registry, int threads)
    : scene_(std::move(scene)), variant_(variant) {
  const VariantInfo& info = registry.find(variant);
  if (threads > 0) omp_set_num_threads(threads);
  threads_ = omp_get_max_threads();
  state_ = buildInitialState(scene_);
  pipeline_ = info.make(*state_);
}

void Simulation::step() { pipeline_.run(*state_, last_times_); }

}  // namespace wake
