// The shedding mode (synthesis/alternating_shedding.h) on the static cylinder channel
// (cylinder_static_quick: D = 1 m, v0 = 1.5 m/s, 1.5 m deep), with Re0 lowered to 500 so that
// both shoulders separate from the start and St raised to 0.6 so that events come every 0.56 s:
// D and f derived from the sampled cylinder and recorded; one event sheds one vertical line per
// side chosen, from the floor to the surface, one shed core off the shoulder, with the
// circulation U_e^2 / (2 f) of the separation point an independent search picks, its vorticity
// in the shear layer's sense; events alternate sides.
#include "synthesis/alternating_shedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "synthesis/strouhal_relation.h"
#include "synthesis/wake_parameters.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"
#include "vortex/biot_savart.h"

namespace wake {
namespace {

constexpr double kCentreY = 4.0, kStrouhal = 0.6;

nlohmann::json sheddingDocument() {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"emission", "shedding"}, {"strouhal", kStrouhal}};
  return doc;
}

SceneConfig sheddingCylinder() {
  return parseScene(sheddingDocument(), test::scenePath("cylinder_static_quick"));
}

TEST(AlternatingShedding, FrequencyAndLengthsDerivedFromTheSampledBody) {
  Simulation sim(sheddingCylinder(), "filament", makeDefaultRegistry(), 1);
  const WakeParameters& w = wakeState(sim.state()).parameters;
  // The cylinder's samples lie on its surface, 2 r = 1 m across.
  EXPECT_NEAR(w.body_width, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(w.emission_frequency, 2.0 * kStrouhal * 1.5 / w.body_width);
  EXPECT_DOUBLE_EQ(w.region_margin, 1.5 * w.body_width);
  EXPECT_DOUBLE_EQ(w.region_taper, w.body_width);
  EXPECT_TRUE(w.surface_images);
  const nlohmann::json& recorded = sim.scene().resolved["wake"];
  EXPECT_EQ(recorded["emission"], "shedding");
  EXPECT_DOUBLE_EQ(recorded["body_width"].get<double>(), w.body_width);
  EXPECT_DOUBLE_EQ(recorded["emission_frequency"].get<double>(), w.emission_frequency);
  EXPECT_DOUBLE_EQ(wakeState(sim.state()).next_emission_time, 1.0 / w.emission_frequency);
}

// The wake section prepares every run of its scene, whatever the variant (core/scene_section.h
// prepare): plain WCSPH on the shedding cylinder gets the same D, resolved keys and Cv corners in
// its frames as the filament run, so the variants of one scene are measured in one region.
TEST(AlternatingShedding, EveryVariantOfTheSceneGetsTheSameRegionAndBody) {
  const SceneConfig scene = sheddingCylinder();
  Simulation filaments(scene, "filament", makeDefaultRegistry(), 1);
  Simulation plain(scene, "wcsph", makeDefaultRegistry(), 1);
  for (const char* key : {"body_width", "nominal_reynolds", "strouhal", "region_margin"})
    EXPECT_EQ(plain.scene().resolved["wake"][key], filaments.scene().resolved["wake"][key]) << key;
  const auto corners = [](const Simulation& sim) {
    std::vector<std::vector<double>> out;
    for (const FrameAttribute& a : sim.state().fields.frameAttributes())
      out.push_back(a.value(sim.state()));
    return out;
  };
  const auto plain_corners = corners(plain);
  ASSERT_EQ(plain_corners.size(), 2u);  // wake_region_min, wake_region_max
  EXPECT_EQ(plain_corners, corners(filaments));
  EXPECT_EQ(plain_corners[0].size(), 3u);
  EXPECT_LT(plain_corners[0][0], plain_corners[1][0]);
}

// Keys only the shedding mode reads are refused in the sections mode, naming the key (rather
// than ignored).
TEST(AlternatingShedding, SheddingKeysAreRefusedInTheSectionsMode) {
  for (const char* key : {"strouhal", "shed_core_ratio", "shed_columns"}) {
    nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
    doc["wake"]["emission"] = "sections";
    doc["wake"].erase("strouhal");
    doc["wake"][key] =
        std::string(key) == "shed_columns" ? nlohmann::json(false) : nlohmann::json(0.3);
    try {
      parseScene(doc, "sections.json");
      ADD_FAILURE() << "accepted wake." << key << " in the sections mode";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("wake." + std::string(key)), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("shedding"), std::string::npos) << e.what();
    }
  }
}

TEST(AlternatingShedding, EmissionFrequencyIsRejectedWhereItIsDerived) {
  nlohmann::json doc = sheddingDocument();
  doc["wake"]["emission_frequency"] = 5.0;
  try {
    parseScene(doc, "shedding.json");
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wake.emission_frequency"), std::string::npos) << what;
    EXPECT_NE(what.find("strouhal"), std::string::npos) << what;
  }
  nlohmann::json paper = sheddingDocument();
  paper["wake"]["circulation"] = "paper";
  EXPECT_THROW(parseScene(paper, "shedding.json"), SceneError);
  EXPECT_EQ(shedSide(1), 1);
  EXPECT_EQ(shedSide(2), -1);
  EXPECT_EQ(shedSide(7), 1);
}

// Without wake.strouhal the street's St is the cylinder's at the scene's nominal Re, rho0 U D / mu
// (cylinder_static_quick: 1000 x 1.5 x 1 / 1 = 1500), recorded with the scene.
TEST(AlternatingShedding, FrequencyFollowsTheNominalReynoldsNumber) {
  for (const double mu : {1.0, 10.0, 25.0}) {
    nlohmann::json doc = sheddingDocument();
    doc["wake"].erase("strouhal");
    doc["fluid"]["dynamic_viscosity"] = mu;
    Simulation sim(parseScene(doc, "x.json"), "filament", makeDefaultRegistry(), 1);
    const WakeParameters& w = wakeState(sim.state()).parameters;
    const double re = 1000.0 * 1.5 * w.body_width / mu;
    EXPECT_NEAR(w.nominal_reynolds, re, 1e-9 * re);
    EXPECT_DOUBLE_EQ(w.strouhal, cylinderStrouhal(re));
    EXPECT_DOUBLE_EQ(w.emission_frequency, 2.0 * w.strouhal * 1.5 / w.body_width);
    EXPECT_TRUE(w.street);
    const nlohmann::json& recorded = sim.scene().resolved["wake"];
    EXPECT_DOUBLE_EQ(recorded["strouhal"].get<double>(), w.strouhal);
    EXPECT_DOUBLE_EQ(recorded["nominal_reynolds"].get<double>(), w.nominal_reynolds);
  }
  // Re 150 and 1500 shed at different frequencies (Roshko: 0.182 and 0.210).
  EXPECT_LT(cylinderStrouhal(150.0), cylinderStrouhal(1500.0) - 0.02);
}

// Below the onset of shedding (mu 40: nominal Re 37.5) no line is shed however the liquid's
// local Re_i compares with Re0; above it, Re0 does not gate the street (Re0 1e9, nominal 1500).
TEST(AlternatingShedding, StreetOnlyAboveTheOnsetAndNotGatedByReZero) {
  const auto linesAfter = [](nlohmann::json doc) {
    doc["wake"].erase("strouhal");
    Simulation sim(parseScene(doc, "x.json"), "filament", makeDefaultRegistry(), 1);
    std::size_t emitted = 0;
    while (sim.state().time < 1.7) {
      sim.step();
      emitted += wakeState(sim.state()).diagnostics.elements_emitted;
    }
    return std::pair{emitted, wakeState(sim.state()).parameters.street};
  };
  nlohmann::json steady = sheddingDocument();
  steady["fluid"]["dynamic_viscosity"] = 40.0;
  steady["wake"]["critical_reynolds"] = 0.0;  // every wetted particle "separates"
  const auto [none, street_off] = linesAfter(steady);
  EXPECT_FALSE(street_off);
  EXPECT_EQ(none, 0u);
  nlohmann::json shedding = sheddingDocument();
  shedding["wake"]["critical_reynolds"] = 1e9;  // no particle reaches Eq. 4's threshold
  const auto [some, street_on] = linesAfter(shedding);
  EXPECT_TRUE(street_on);
  EXPECT_EQ(some, 1u);  // f = 2 x 0.210 x 1.5 / 1 = 0.63 Hz: one event, at t = 1.59 s
}

// The vortex particle baseline keeps its own clock in a shedding scene (the paper's f = 5 per s,
// wake.vortex_emission_frequency) while the filaments run on the street's; each is recorded,
// and the key is refused where it does nothing (the sections mode).
TEST(AlternatingShedding, VortexParticleBaselineKeepsItsOwnClock) {
  const SceneConfig scene = sheddingCylinder();
  Simulation filaments(scene, "filament", makeDefaultRegistry(), 1);
  Simulation particles(scene, "vortex_particle", makeDefaultRegistry(), 1);
  const WakeParameters& street = wakeState(filaments.state()).parameters;
  const WakeParameters& own = wakeState(particles.state()).parameters;
  EXPECT_DOUBLE_EQ(street.emission_frequency, 2.0 * kStrouhal * 1.5 / street.body_width);
  EXPECT_DOUBLE_EQ(own.emission_frequency, 5.0);
  EXPECT_DOUBLE_EQ(wakeState(particles.state()).next_emission_time, 0.2);
  EXPECT_DOUBLE_EQ(particles.scene().resolved["wake"]["emission_frequency"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(filaments.scene().resolved["wake"]["emission_frequency"].get<double>(),
                   street.emission_frequency);
  std::size_t emitting_steps = 0;
  while (particles.state().time < 0.45) {
    particles.step();
    if (wakeState(particles.state()).diagnostics.elements_emitted > 0) ++emitting_steps;
  }
  EXPECT_EQ(emitting_steps, 2u);  // events at 0.2 s and 0.4 s, none from the street's 1.59 s
  nlohmann::json doc = sheddingDocument();
  doc["wake"]["vortex_emission_frequency"] = 2.0;
  EXPECT_DOUBLE_EQ(parseScene(doc, "x.json").section<WakeParameters>().vortex_emission_frequency,
                   2.0);
  doc["wake"].erase("strouhal");
  doc["wake"]["emission"] = "sections";
  try {
    parseScene(doc, "x.json");
    ADD_FAILURE() << "accepted wake.vortex_emission_frequency in the sections mode";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("wake.vortex_emission_frequency"), std::string::npos);
  }
}

// One call of emitShedFilaments per side on a developed flow, against a search of the
// separation result written here.
TEST(AlternatingShedding, OneVerticalLinePerSideWithTheShearLayersCirculation) {
  Simulation sim(sheddingCylinder(), "wcsph", makeDefaultRegistry(), 1);
  for (int k = 0; k < 60; ++k) sim.step();
  SimulationState& s = sim.state();
  s.liquid_grid.build(s.liquid.position);
  SeparationResult separation;
  detectSeparation(s, wakeState(s).parameters.critical_reynolds, separation);
  NeighbourLists scratch;
  const double core = shedCoreRadius(wakeState(s).parameters, wakeState(s).parameters.body_width);
  EXPECT_DOUBLE_EQ(core, 0.5);  // h: 0.25 D is thinner than the kernel on the quick cylinder
  for (const int side : {1, -1}) {
    double best = -1.0;
    std::uint32_t at = 0;
    for (std::uint32_t p = 0; p < s.boundary.size(); ++p)
      if (s.boundary.body[p] == 1 && separation.liquid_count[p] > 0 &&
          side * (s.boundary.position[p].y - kCentreY) > 0.0 && separation.reynolds[p] > best)
        best = separation.reynolds[p], at = p;
    ASSERT_GT(best, 0.0) << "no wetted particle on side " << side;
    FilamentSet out;
    ASSERT_EQ(emitShedFilaments(s, separation, side, out, scratch), 1u);
    const Filament& f = out.filament(0);
    const double speed = norm(separation.mean_relative_velocity[at]);
    EXPECT_NEAR(f.circulation, speed * speed / (2.0 * wakeState(s).parameters.emission_frequency),
                1e-12 * f.circulation);
    EXPECT_DOUBLE_EQ(f.core_radius, core);
    const auto nodes = out.nodes(0);
    ASSERT_GE(nodes.size(), 5u);  // 1.5 m of liquid at node_spacing 0.25 m, less at the shoulder
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      // On the shoulder's vertical, one core across the flow from the 0.5 m radius.
      EXPECT_NEAR(side * (nodes[k].y - kCentreY), 0.5 + core, 0.02) << "node " << k;
      EXPECT_NEAR(nodes[k].x, 5.0, 0.1) << "node " << k;
      if (k > 0) {
        EXPECT_LE(norm(nodes[k] - nodes[k - 1]), wakeState(s).parameters.node_spacing + 1e-12);
      }
    }
    // Floor to surface, downwards on the +y side (vorticity -z there), upwards on the -y side.
    const Vec3 top = side > 0 ? nodes.front() : nodes.back();
    const Vec3 bottom = side > 0 ? nodes.back() : nodes.front();
    EXPECT_DOUBLE_EQ(bottom.z, 0.0);
    EXPECT_NEAR(top.z, 1.5, s.kernel.supportRadius());
    EXPECT_EQ(out.segmentEnabled()[nodes.size() - 1], 0);
    EXPECT_EQ(out.enabledSegmentCount(), nodes.size() - 1);
    // The shear layer's sense: between the line and the cylinder the line drives the liquid
    // upstream (the +y line turns clockwise seen from above, the -y one anticlockwise).
    const Vec3 inboard{5.0, kCentreY + side * 0.5 * (0.5 + core), 0.75};
    Vec3 u;
    inducedVelocity(out, std::span<const Vec3>(&inboard, 1), std::span<Vec3>(&u, 1));
    EXPECT_LT(u.x, 0.0) << "side " << side;
  }
}

// Horizontal extent (m) of the alive line with the most horizontal spread: 0 for vertical lines.
double largestTilt(const FilamentSet& lines) {
  double worst = 0.0;
  for (std::size_t f = 0; f < lines.filamentCount(); ++f) {
    const auto nodes = lines.nodes(f);
    for (const Vec3& a : nodes)
      for (const Vec3& b : nodes) worst = std::max(worst, std::hypot(a.x - b.x, a.y - b.y));
  }
  return worst;
}

// Through three events of the filament variant: one line each, sides +, -, + in turn. The lines
// move as columns and stay vertical (to the spread their nodes' induced velocities give); moved
// node by node, the channel's vertical shear tilts them along the flow.
TEST(AlternatingShedding, EventsAlternateSides) {
  {
    nlohmann::json doc = sheddingDocument();
    doc["wake"]["shed_columns"] = false;
    Simulation nodewise(parseScene(doc, "x.json"), "filament", makeDefaultRegistry(), 1);
    while (nodewise.state().time < 1.8) nodewise.step();
    const double tilt = largestTilt(wakeState(nodewise.state()).filaments);
    std::printf("node by node: largest horizontal spread of a line at %.2f s: %.3f m\n",
                nodewise.state().time, tilt);
    EXPECT_GT(tilt, 0.5);  // measured 0.90 m
  }
  Simulation sim(sheddingCylinder(), "filament", makeDefaultRegistry(), 1);
  SimulationState& s = sim.state();
  std::vector<double> born_y;
  while (born_y.size() < 3 && s.time < 2.0) {
    sim.step();
    if (wakeState(s).diagnostics.elements_emitted == 0) continue;
    ASSERT_EQ(wakeState(s).diagnostics.elements_emitted, 1u) << "t = " << s.time;
    const auto nodes = wakeState(s).filaments.nodes(wakeState(s).filaments.filamentCount() - 1);
    born_y.push_back(nodes[0].y);
  }
  ASSERT_EQ(born_y.size(), 3u);
  const double tilt = largestTilt(wakeState(s).filaments);
  std::printf("as columns: largest horizontal spread of a line at %.2f s: %.3f m\n", s.time, tilt);
  // The shoulder samples of the cylinder at different heights lie up to a boundary spacing
  // (0.125 m) apart around it, so a line is born that crooked; as columns it stays so (0.095 m).
  EXPECT_LT(tilt, 0.15);
  EXPECT_GT(born_y[0], kCentreY + 0.5);
  EXPECT_LT(born_y[1], kCentreY - 0.5);
  EXPECT_GT(born_y[2], kCentreY + 0.5);
}

}  // namespace
}  // namespace wake
