// Scene validation: every bad input names the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "scene/json_reader.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "scene_paths.h"
#include "synthesis/wake_parameters.h"

namespace wake {
namespace {

nlohmann::json minimalScene() {
  return nlohmann::json::parse(R"({
    "name": "t",
    "discretisation": {"support_radius": 0.1},
    "tank": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "liquid_blocks": [{"min": [0, 0, 0], "max": [0.5, 0.5, 0.5]}]
  })");
}

std::string errorOf(const nlohmann::json& doc) {
  try {
    parseScene(doc, "scene.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneLoader, ReadsEveryShippedScene) {
  for (const char* name :
       {"hydrostatic_quick", "hydrostatic_large", "dam_break_quick", "dam_break_large",
        "cylinder_static_quick", "cylinder_static_paper", "bunny_quick", "bunny_paper",
        "cylinder_moving_quick", "cylinder_moving_paper", "cylinder_still_quick",
        "cylinder_static_reference", "cylinder_slab_reference", "cylinder_slab_quick"}) {
    SceneConfig s = loadSceneFile(test::scenePath(name));
    EXPECT_EQ(s.name, name);
    EXPECT_LT(s.sph.spacing, s.sph.support_radius);
  }
}

TEST(SceneLoader, DefaultsAreRecordedInTheResolvedParameters) {
  SceneConfig s = parseScene(minimalScene(), "scene.json");
  EXPECT_DOUBLE_EQ(s.sph.spacing, 0.05);
  EXPECT_EQ(s.resolved["discretisation"]["spacing"], 0.05);
  EXPECT_EQ(s.resolved["fluid"]["rest_density"], 1000.0);
  EXPECT_EQ(s.resolved["time"]["mode"], "adaptive");
}

// A discretisation choice `key`: without it the scene reads `fallback` and records it; with
// `other` it reads and records that; `bad` is refused with an error naming the key and `other`
// among the allowed values. Returns the scenes read without the key and with `other`.
std::pair<SceneConfig, SceneConfig> expectDiscretisationChoice(const std::string& key,
                                                               const std::string& fallback,
                                                               const std::string& other,
                                                               const std::string& bad) {
  SceneConfig defaults = parseScene(minimalScene(), "scene.json");
  EXPECT_EQ(defaults.resolved["discretisation"][key], fallback);
  nlohmann::json doc = minimalScene();
  doc["discretisation"][key] = other;
  SceneConfig chosen = parseScene(doc, "scene.json");
  EXPECT_EQ(chosen.resolved["discretisation"][key], other);
  doc["discretisation"][key] = bad;
  const std::string e = errorOf(doc);
  EXPECT_NE(e.find("'discretisation." + key + "'"), std::string::npos) << e;
  EXPECT_NE(e.find(other), std::string::npos) << e;
  return {defaults, chosen};
}

TEST(SceneLoader, KernelShapeIsAChoiceRecordedWithTheParameters) {
  const auto [defaults, chosen] =
      expectDiscretisationChoice("kernel", "cubic_spline", "wendland_c2", "gaussian");
  EXPECT_EQ(defaults.sph.kernel_shape, KernelShape::kCubicSpline);
  EXPECT_EQ(chosen.sph.kernel_shape, KernelShape::kWendlandC2);
}

TEST(SceneLoader, PrecisionIsAChoiceRecordedWithTheParameters) {
  const auto [defaults, chosen] =
      expectDiscretisationChoice("precision", "double", "float", "half");
  EXPECT_EQ(defaults.sph.precision, Precision::kDouble);
  EXPECT_EQ(chosen.sph.precision, Precision::kFloat);
}

// fluid.pressure_reference: absolute by default (no level recorded); hydrostatic takes its level
// at the highest liquid block's top in still water, one support radius (0.1 m) below it but not
// below the floor where something drives flow (a block in motion, a moving obstacle, a channel),
// or fluid.still_surface_z inside the tank; it needs gravity along -z, and still_surface_z alone
// is an error rather than ignored.
TEST(SceneLoader, HydrostaticPressureReferenceResolvesItsStillSurface) {
  SceneConfig s = parseScene(minimalScene(), "scene.json");
  EXPECT_EQ(s.sph.pressure_reference, PressureReference::kAbsolute);
  EXPECT_EQ(s.resolved["fluid"]["pressure_reference"], "absolute");
  EXPECT_FALSE(s.resolved["fluid"].contains("still_surface_z"));

  nlohmann::json doc = minimalScene();
  doc["liquid_blocks"].push_back({{"min", {0.5, 0.5, 0.0}}, {"max", {1.0, 1.0, 0.7}}});
  doc["fluid"]["pressure_reference"] = "hydrostatic";
  s = parseScene(doc, "scene.json");
  EXPECT_EQ(s.sph.pressure_reference, PressureReference::kHydrostatic);
  EXPECT_DOUBLE_EQ(s.sph.still_surface_z, 0.7);
  EXPECT_DOUBLE_EQ(s.resolved["fluid"]["still_surface_z"].get<double>(), 0.7);

  nlohmann::json flowing = doc;  // one block in motion: the surface may move, the level drops h
  flowing["liquid_blocks"][0]["velocity"] = {0.1, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(parseScene(flowing, "scene.json").sph.still_surface_z, 0.6);
  nlohmann::json towed = doc;  // a moving obstacle: the same
  towed["obstacles"] = {
      {{"name", "post"},
       {"shape", "cylinder"},
       {"radius", 0.1},
       {"height", 0.9},
       {"position", {0.25, 0.75, 0.0}},
       {"spacing", 0.05},
       {"motion", {{"type", "constant_velocity"}, {"velocity", {0.2, 0.0, 0.0}}}}}};
  EXPECT_DOUBLE_EQ(parseScene(towed, "scene.json").sph.still_surface_z, 0.6);
  nlohmann::json at_rest = towed;  // the same obstacle standing still: still water
  at_rest["obstacles"][0].erase("motion");
  EXPECT_DOUBLE_EQ(parseScene(at_rest, "scene.json").sph.still_surface_z, 0.7);

  nlohmann::json shallow = minimalScene();  // 0.05 m of moving liquid: the level stops at the floor
  shallow["liquid_blocks"][0]["max"][2] = 0.05;
  shallow["liquid_blocks"][0]["velocity"] = {0.1, 0.0, 0.0};
  shallow["fluid"]["pressure_reference"] = "hydrostatic";
  EXPECT_EQ(parseScene(shallow, "scene.json").sph.still_surface_z, 0.0);

  doc["fluid"]["still_surface_z"] = 0.4;
  s = parseScene(doc, "scene.json");
  EXPECT_DOUBLE_EQ(s.sph.still_surface_z, 0.4);
  EXPECT_EQ(s.resolved["fluid"]["still_surface_z"], 0.4);

  nlohmann::json upwards = doc;  // gravity along +z has no hydrostatic pressure below a surface
  upwards["fluid"]["gravity"] = {0.0, 0.0, 9.81};
  const std::string missing = errorOf(upwards);
  EXPECT_NE(missing.find("'fluid.pressure_reference'"), std::string::npos) << missing;

  doc["fluid"]["still_surface_z"] = 1.5;  // above the tank (0-1 m)
  std::string e = errorOf(doc);
  EXPECT_NE(e.find("'fluid.still_surface_z'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.000000, 1.000000]"), std::string::npos) << e;

  doc["fluid"]["still_surface_z"] = 0.4;
  doc["fluid"]["gravity"] = {1.0, 0.0, -9.81};
  e = errorOf(doc);
  EXPECT_NE(e.find("'fluid.pressure_reference'"), std::string::npos) << e;
  EXPECT_NE(e.find("along -z"), std::string::npos) << e;

  doc["fluid"].erase("gravity");
  doc["fluid"]["pressure_reference"] = "absolute";
  e = errorOf(doc);
  EXPECT_NE(e.find("'fluid.still_surface_z'"), std::string::npos) << e;

  doc["fluid"]["pressure_reference"] = "gauge";
  e = errorOf(doc);
  EXPECT_NE(e.find("'fluid.pressure_reference'"), std::string::npos) << e;
  EXPECT_NE(e.find("hydrostatic"), std::string::npos) << e;
}

// time.relaxation_time holds the liquid in its tank while it settles: a side face left open
// (a channel's ends) would let it flow out, so the loader refuses the pair, naming the face; an
// open top is what every tank has.
TEST(SceneLoader, SettlingNeedsATankClosedButForItsTop) {
  nlohmann::json doc = minimalScene();
  doc["time"]["relaxation_time"] = 0.5;
  EXPECT_DOUBLE_EQ(parseScene(doc, "scene.json").relaxation_time, 0.5);
  doc["tank"]["open_faces"] = {"x+", "z+"};
  const std::string e = errorOf(doc);
  EXPECT_NE(e.find("'time.relaxation_time'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"x+\""), std::string::npos) << e;
  doc["time"]["relaxation_time"] = 0.0;
  EXPECT_NO_THROW(parseScene(doc, "scene.json"));
}

// wake.vertex_offset was renamed wake.node_offset (it moves filament nodes, not mesh vertices):
// the old name is still read, as the new one, with a notice naming both; the resolved scene
// records the new name; both at once are refused.
TEST(SceneLoader, RenamedKeyIsReadUnderItsNewNameWithANotice) {
  nlohmann::json doc = minimalScene();
  doc["wake"] = {{"node_offset", 0.05}};
  SceneConfig s = parseScene(doc, "scene.json");
  EXPECT_DOUBLE_EQ(s.section<WakeParameters>().node_offset, 0.05);
  EXPECT_TRUE(s.notices.empty());

  doc["wake"] = {{"vertex_offset", 0.05}};
  s = parseScene(doc, "scene.json");
  EXPECT_DOUBLE_EQ(s.section<WakeParameters>().node_offset, 0.05);
  ASSERT_EQ(s.notices.size(), 1u);
  EXPECT_NE(s.notices[0].find("scene.json"), std::string::npos) << s.notices[0];
  EXPECT_NE(s.notices[0].find("'wake.vertex_offset' is deprecated"), std::string::npos)
      << s.notices[0];
  EXPECT_NE(s.notices[0].find("'wake.node_offset'"), std::string::npos) << s.notices[0];
  EXPECT_EQ(s.resolved["wake"]["node_offset"], 0.05);
  EXPECT_FALSE(s.resolved["wake"].contains("vertex_offset"));

  doc["wake"]["vertex_offset"] = 1.0;  // the range is the new key's, [0, h]
  std::string e = errorOf(doc);
  EXPECT_NE(e.find("'wake.node_offset'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 0.1]"), std::string::npos) << e;

  doc["wake"] = {{"vertex_offset", 0.05}, {"node_offset", 0.05}};
  e = errorOf(doc);
  EXPECT_NE(e.find("'wake.vertex_offset'"), std::string::npos) << e;
  EXPECT_NE(e.find("give only 'node_offset'"), std::string::npos) << e;
}

TEST(SceneLoader, UnknownKeySuggestsTheClosestKnownKey) {
  nlohmann::json doc = minimalScene();
  doc["fluid"] = {{"sped_of_sound", 20.0}};
  const std::string e = errorOf(doc);
  EXPECT_NE(e.find("scene.json"), std::string::npos) << e;
  EXPECT_NE(e.find("'fluid.sped_of_sound'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'speed_of_sound'"), std::string::npos) << e;
}

TEST(SceneLoader, OutOfRangeValuesNameKeyAndRange) {
  nlohmann::json doc = minimalScene();
  doc["discretisation"]["support_radius"] = -1.0;
  EXPECT_NE(errorOf(doc).find("'discretisation.support_radius': must be in (0, inf)"),
            std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["discretisation"]["spacing"] = 0.1;  // spacing >= h
  EXPECT_NE(errorOf(doc).find("'discretisation.spacing': must be in (0, 0.1)"), std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["time"] = {{"output_interval", 0.0}};
  EXPECT_NE(errorOf(doc).find("'time.output_interval'"), std::string::npos);
}

TEST(SceneLoader, WrongTypesAreRejected) {
  nlohmann::json doc = minimalScene();
  doc["fluid"] = {{"rest_density", "water"}};
  EXPECT_NE(errorOf(doc).find("'fluid.rest_density': must be a number"), std::string::npos);
  doc = minimalScene();
  doc["tank"]["min"] = {0, 0};
  EXPECT_NE(errorOf(doc).find("'tank.min': must be an array of 3 numbers"), std::string::npos);
  doc = minimalScene();
  doc["time"] = {{"mode", "implicit"}};
  EXPECT_NE(errorOf(doc).find("must be one of \"adaptive\", \"fixed\""), std::string::npos);
}

TEST(SceneLoader, GeometryMustBeConsistent) {
  nlohmann::json doc = minimalScene();
  doc["liquid_blocks"][0]["max"] = {2.0, 0.5, 0.5};
  EXPECT_NE(errorOf(doc).find("'liquid_blocks[0].min': the block [0, 2] x"), std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["tank"]["max"] = {1, 0, 1};
  EXPECT_NE(errorOf(doc).find("'tank.max': max must exceed min"), std::string::npos);
  doc = minimalScene();
  doc.erase("liquid_blocks");
  EXPECT_NE(errorOf(doc).find("'liquid_blocks': is required"), std::string::npos);
}

TEST(SceneLoader, ObstacleAndChannelErrorsNameTheKey) {
  nlohmann::json doc = minimalScene();
  doc["obstacles"] = {
      {{"shape", "mesh"}, {"file", "no_such_mesh.off"}, {"position", {0.5, 0.5, 0}}}};
  EXPECT_NE(errorOf(doc).find("'obstacles[0].file': mesh file"), std::string::npos) << errorOf(doc);
  doc = minimalScene();
  doc["obstacles"] = {{{"radius", 0.1}, {"height", 0.5}, {"position", {5, 0.5, 0}}}};
  EXPECT_NE(errorOf(doc).find("'obstacles[0].position': the obstacle must be placed inside"),
            std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["obstacles"] = {
      {{"radius", 0.1},
       {"height", 0.5},
       {"position", {0.5, 0.5, 0}},
       {"motion", {{"type", "path"}, {"waypoints", {{{"time", 1.0}, {"offset", {0, 0, 0}}}}}}}}};
  EXPECT_NE(errorOf(doc).find("'obstacles[0].motion.waypoints': a path needs at least 2"),
            std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["channel"] = {{"speed", 1.0}, {"depth", 0.5}};
  EXPECT_NE(errorOf(doc).find("a channel needs tank.open_faces"), std::string::npos)
      << errorOf(doc);
  doc = minimalScene();
  doc["tank"]["open_faces"] = {"top"};
  EXPECT_NE(errorOf(doc).find("'tank.open_faces': entries must be one of"), std::string::npos);
}

TEST(SceneLoader, ObstaclesMustStayInsideTheTankWithTheRangeNamed) {
  nlohmann::json doc = minimalScene();
  doc["obstacles"] = {{{"radius", 0.1}, {"height", 0.5}, {"position", {0.95, 0.5, 0}}}};
  std::string e = errorOf(doc);
  EXPECT_NE(e.find("scene.json: key 'obstacles[0].radius': the cylinder (axis at x = 0.95 m at "
                   "t = 0 s, radius 0.1 m) must stay inside the tank's inner box [0, 1] x [0, 1] "
                   "x [0, 1]"),
            std::string::npos)
      << e;
  // Towed at 1 m/s from x = 0.5, it would be in the wall before time.end_time = 1 s.
  doc["obstacles"][0]["position"] = {0.5, 0.5, 0};
  doc["obstacles"][0]["motion"] = {{"type", "constant_velocity"}, {"velocity", {1, 0, 0}}};
  e = errorOf(doc);
  EXPECT_NE(e.find("'obstacles[0].motion': the cylinder (axis at x = 1.5 m at t = 1 s"),
            std::string::npos)
      << e;
  doc["time"] = {{"end_time", 0.3}};  // a shorter run keeps it inside
  EXPECT_EQ(errorOf(doc), "");
  doc = minimalScene();
  doc["liquid_blocks"][0]["max"] = {0.5, 0.5, 1.5};
  e = errorOf(doc);
  EXPECT_NE(e.find("'liquid_blocks[0].min': the block [0, 0.5] x [0, 0.5] x [0, 1.5] must lie "
                   "inside the tank's inner box [0, 1] x [0, 1] x [0, 1]"),
            std::string::npos)
      << e;
}

TEST(SceneLoader, MeshPathsTheFileSystemRefusesAreSceneErrors) {
  // Found by the scene-parser fuzzer: a name longer than the file system allows (ENAMETOOLONG)
  // made std::filesystem throw past the loader and end the program.
  nlohmann::json doc = minimalScene();
  doc["obstacles"] = {
      {{"shape", "mesh"}, {"file", std::string(300, 'x')}, {"position", {0.5, 0.5, 0}}}};
  EXPECT_NE(errorOf(doc).find("'obstacles[0].file': mesh file"), std::string::npos) << errorOf(doc);
  doc["obstacles"][0]["file"] = "/";  // a folder, not a mesh file
  EXPECT_NE(errorOf(doc).find("is not a file"), std::string::npos) << errorOf(doc);
}

TEST(SceneLoader, MissingOrBrokenFileIsNamed) {
  try {
    loadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.json"), std::string::npos);
  }
}

// wake-run --set: one value replaced, a nested key created, a bare word read as a string, and
// every malformed override named.
TEST(SceneLoader, OverridesReplaceSingleValuesBeforeReading) {
  const std::string path = test::scenePath("cylinder_static_quick");
  const SceneConfig s = loadSceneFile(
      path, {"fluid.viscosity_alpha=0.02", "wake.emission=sections", "time.end_time=3"});
  EXPECT_EQ(s.sph.viscosity_alpha, 0.02);
  EXPECT_EQ(s.end_time, 3.0);
  EXPECT_EQ(s.section<WakeParameters>().emission, WakeParameters::Emission::kSections);
  EXPECT_EQ(s.resolved["fluid"]["viscosity_alpha"], 0.02);
  EXPECT_EQ(s.document["wake"]["emission"], "sections");
  const SceneConfig nested = loadSceneFile(path, {"faults.max_speed=40"});
  EXPECT_EQ(nested.fault_limits.max_speed, 40.0);
  for (const std::string bad : {"fluid.viscosity_alpha", "=3", "fluid..x=1", "name.x=1"}) {
    try {
      loadSceneFile(path, {bad});
      ADD_FAILURE() << "override '" << bad << "' was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  // A key the scene does not know is the loader's usual error.
  EXPECT_THROW(loadSceneFile(path, {"fluid.viscosity=0.1"}), SceneError);
}

TEST(EditDistance, CountsEdits) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("same", "same"), 0u);
}

}  // namespace
}  // namespace wake
