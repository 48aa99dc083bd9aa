#include "runner/simulation.h"

#include <omp.h>

#include <sstream>

#include "core/fault_check.h"
#include "runner/scene_builder.h"
#include "sph/start_relaxation.h"
#include "variants/wcsph_stages.h"

namespace wake {
namespace {

// Which bound chose the last step's dt (sph/time_step_control.cpp), for the fault message.
std::string stepBound(const SimulationState& s) {
  std::ostringstream out;
  if (!s.time_step.adaptive) {
    out << "the fixed time.dt";
  } else if (s.dt == s.time_step.max_dt) {
    out << "time.max_dt";
  } else if (s.stats.dt_force <= s.stats.dt_cfl) {
    out << "the force bound (a_max = " << s.stats.max_acceleration << " m/s^2)";
  } else {
    out << "the CFL bound (v_max = " << s.stats.max_speed << " m/s)";
  }
  return out.str();
}

// Throws SimulationFault if the step from `time_before` did not advance the clock usefully.
void requireClockAdvanced(const SimulationState& s, double time_before, double floor,
                          const char* where) {
  if (s.time > time_before && s.dt >= floor) return;
  std::ostringstream msg;
  msg << where << "step " << s.step << " (t = " << s.time << " s): time step dt = " << s.dt << " s "
      << (s.time > time_before ? "is below" : "does not advance the clock; allowed:")
      << " the smallest time step " << floor << " s (1e-6 h / c), set by " << stepBound(s);
  throw SimulationFault(msg.str(), s.step, 0);
}

// The settling's first stage: a stop request ends it (it may run for minutes), and so does a
// step that does not advance its clock (it would never end).
Stage settlingGuard(const std::atomic<bool>* stop_requested, double floor, double duration) {
  double time_before = 0.0;
  return {"settling guard", TimingColumn::kSphSolver, [=](SimulationState& s) mutable {
            if (stop_requested && stop_requested->load()) {
              std::ostringstream msg;
              msg << "stopped by a signal while settling the start (time.relaxation_time), at "
                  << s.time << " s of " << duration << " s, settling step " << s.step;
              throw StartInterrupted(msg.str());
            }
            if (s.step > 0) requireClockAdvanced(s, time_before, floor, "settling the start: ");
            time_before = s.time;
          }};
}

}  // namespace

Simulation::Simulation(SceneConfig scene, const std::string& variant,
                       const VariantRegistry& registry, int threads, bool settle_start,
                       const std::atomic<bool>* stop_requested)
    : scene_(std::move(scene)), variant_(variant) {
  const VariantInfo& info = registry.find(variant);
  variant_table_ = registry.labels();
  if (threads > 0) omp_set_num_threads(threads);
  threads_ = omp_get_max_threads();
  state_ = buildInitialState(scene_, &obstacles_);
  if (settle_start && scene_.relaxation_time > 0.0) {
    Pipeline forces;
    forces.append(
        settlingGuard(stop_requested, minimumTimeStep(scene_.sph), scene_.relaxation_time));
    appendSphDensityAndForceStages(forces, *state_);
    relaxation_ = relaxStart(*state_, forces, scene_.relaxation_time, scene_.relaxation_damping);
  }
  pipeline_ = info.make(*state_);
  // What the sections' prepare hooks and the pipeline derived from the built scene (the body's
  // width, a variant's own clock) is recorded with the scene, over the values read.
  for (const auto& [section, values] : state_->fields.resolved()) {
    nlohmann::json& into = scene_.resolved[section];
    for (const auto& [key, v] : values.numbers) into[key] = v;
    for (const auto& [key, v] : values.booleans) into[key] = v;
    for (const auto& [key, v] : values.choices) into[key] = v;
  }
}

const std::string& Simulation::variantLabel() const {
  for (const auto& [name, label] : variant_table_)
    if (name == variant_) return label;
  return variant_;  // not reached: the constructor found the variant in the registry
}

void Simulation::step() {
  const double time_before = state_->time;
  pipeline_.run(*state_, last_times_);
  requireClockAdvanced(*state_, time_before, minimumTimeStep(scene_.sph), "");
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
