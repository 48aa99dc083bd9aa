#include "runner/simulation.h"

#include <omp.h>

#include "runner/scene_builder.h"
#include "sph/start_relaxation.h"
#include "variants/wcsph_stages.h"
#include "wake/wake_state.h"

namespace wake {

Simulation::Simulation(SceneConfig scene, const std::string& variant,
                       const VariantRegistry& registry, int threads, bool settle_start)
    : scene_(std::move(scene)), variant_(variant) {
  const VariantInfo& info = registry.find(variant);
  if (threads > 0) omp_set_num_threads(threads);
  threads_ = omp_get_max_threads();
  state_ = buildInitialState(scene_, &obstacles_);
  // What the shedding mode derives from the sampled obstacle is recorded with the scene.
  if (const WakeParameters& p = wakeState(*state_).parameters;
      p.emission == WakeParameters::Emission::kShedding) {
    nlohmann::json& w = scene_.resolved["wake"];
    w["body_width"] = p.body_width;
    w["emission_frequency"] = p.emission_frequency;
    w["region_margin"] = p.region_margin;
    w["region_taper"] = p.region_taper;
  }
  if (settle_start && scene_.relaxation_time > 0.0) {
    Pipeline forces;
    appendSphDensityAndForceStages(forces, *state_);
    relaxation_ = relaxStart(*state_, forces, scene_.relaxation_time, scene_.relaxation_damping);
  }
  pipeline_ = info.make(*state_);
}

void Simulation::step() {
  pipeline_.run(*state_, last_times_);
}

std::size_t Simulation::liquidInsideObstacles() const {
  const LiquidParticles& f = state_->liquid;
  std::size_t inside = 0;
  for (const ObstacleGeometry& g : obstacles_) {
    // Test in the obstacle's own frame at t = 0: move the particle back instead of the mesh.
    const Vec3 shift = g.path.offset(state_->time);
    const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static) reduction(+ : inside)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (g.contains(f.position[i] - shift)) ++inside;
    }
  }
  return inside;
}

}  // namespace wake
