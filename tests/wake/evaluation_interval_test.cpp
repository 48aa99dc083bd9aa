// Staleness of the induced velocity between evaluations (WakeParameters::evaluation_interval):
// on the quick cylinder channel with the filament variant (Re0 = 500, emission from t = 0.2 s),
// after each step the u' every liquid particle in Cv carries is compared with the field of the
// current filaments at its current position (direct Eq. 10). With an interval of 1 the
// difference is one step's motion of liquid and filaments; with 4, up to four steps'. Relative
// RMS over the liquid in Cv, averaged over steps 60-140 (measured values in the messages).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../runner/scene_paths.h"
#include "core/induced_velocity.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"
#include "vortex/biot_savart.h"

namespace wake {
namespace {

double meanStaleness(int interval) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"evaluation_interval", interval}};
  Simulation sim(parseScene(doc, "interval.json"), "filament", makeDefaultRegistry(), 2);
  SimulationState& s = sim.state();
  double sum = 0.0;
  int samples = 0;
  for (int step = 0; step < 140; ++step) {
    sim.step();
    if (step < 60 || wakeState(s).filaments.filamentCount() == 0) continue;
    std::vector<Vec3> points, stale;
    for (std::size_t i = 0; i < s.liquid.size(); ++i)
      if (wakeState(s).region.contains(s.liquid.position[i]) &&
          squaredNorm(s.liquid.field(kInducedVelocity)[i]) > 0) {
        points.push_back(s.liquid.position[i]);
        stale.push_back(s.liquid.field(kInducedVelocity)[i]);
      }
    std::vector<Vec3> fresh(points.size());
    inducedVelocity(wakeState(s).filaments, points, fresh);
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      num += squaredNorm(stale[k] - fresh[k]);
      den += squaredNorm(fresh[k]);
    }
    if (den > 0.0) sum += std::sqrt(num / den), ++samples;
  }
  EXPECT_GT(samples, 50);
  return sum / samples;
}

TEST(EvaluationInterval, StalenessGrowsWithTheIntervalAndStaysSmall) {
  const double every = meanStaleness(1);
  const double fourth = meanStaleness(4);
  RecordProperty("staleness_interval_1", std::to_string(every));
  RecordProperty("staleness_interval_4", std::to_string(fourth));
  std::printf("relative RMS staleness of u': interval 1: %.4f, interval 4: %.4f\n", every, fourth);
  EXPECT_GT(fourth, every);
  EXPECT_LT(fourth, 0.1);
}

}  // namespace
}  // namespace wake
