// The benchmarks' scene: a cube-ish block of about `particles` liquid particles at rest in a
// closed tank, spacing 0.02 m, support radius h = 0.04 m (~29-33 neighbours), after one WCSPH step
// so that neighbour lists, densities and pressures are in place. `sections` adds scene sections
// (e.g. a variant's parameters) to the document; `kernel` is discretisation.kernel and
// `precision` discretisation.precision.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "variants/variant_registry.h"

namespace wake::bench {

inline std::unique_ptr<Simulation> makeRestingBlock(long particles, int threads,
                                                    const nlohmann::json& sections = {},
                                                    const std::string& kernel = "cubic_spline",
                                                    const std::string& precision = "double") {
  const double s = 0.02;
  const int side = static_cast<int>(std::cbrt(static_cast<double>(particles)));
  const double edge = side * s;
  nlohmann::json doc = {
      {"name", "bench_block_" + std::to_string(particles)},
      {"fluid", {{"speed_of_sound", 30.0}, {"viscosity_alpha", 0.05}}},
      {"discretisation",
       {{"support_radius", 2 * s}, {"spacing", s}, {"kernel", kernel}, {"precision", precision}}},
      {"tank",
       {{"min", {0, 0, 0}},
        {"max", {edge, edge, 1.2 * edge}},
        {"open_faces", nlohmann::json::array()}}},
      {"liquid_blocks",
       {{{"min", {0, 0, 0}}, {"max", {edge, edge, edge}}, {"hydrostatic", true}}}}};
  if (sections.is_object()) doc.update(sections);
  auto sim = std::make_unique<Simulation>(parseScene(doc, "benchmark"), "wcsph",
                                          makeDefaultRegistry(), threads);
  sim->step();
  return sim;
}

}  // namespace wake::bench
