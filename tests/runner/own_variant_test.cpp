// A variant with a per-particle field, a step counter and a scene section of its own, built the
// way the README's "Adding a variant" says: its stage code and section (this file's first half),
// one registry line and one CMake line, and nothing in the runner. The output's frames, the step
// table, the XDMF sidecar and the checkpoint must carry the field and counter by their
// declarations alone; the loader must read, check and store the section by its declaration alone.
//
// The field is each particle's age in steps (+ the section's `increment` at the end of every
// step), so it remembers: if the Z-order re-sorting, the channel's outflow removal or its inflow
// injection did not carry it along, ages would mix. The oracle is a map id -> steps seen, kept by
// the test from the ids present after each step. The static cylinder's channel re-sorts every 20
// steps, removes liquid at its outflow from the start and injects its first layer after about 35
// steps.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/simulation_state.h"
#include "runner/checkpoint.h"
#include "runner/hdf5_output.h"
#include "runner/run_loop.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"
#include "variants/wcsph_stages.h"

namespace wake {
namespace {

// ---- the variant's stage code --------------------------------------------------------------
inline constexpr ParticleField<double> kAge{
    {"age_steps", "1", "steps since the particle entered the liquid"}};

// The scene's "aging" section: how much a step adds to the age, and a length whose default
// follows from the discretisation (read by nothing but the test: it shows the derived hook).
struct AgingParameters {
  double increment = 1.0;
  double horizon = 0.0;  // m; 0 selects the support radius
};

SectionDeclaration<AgingParameters> agingSection() {
  return SectionDeclaration<AgingParameters>("aging", "Optional; read by the test's `aging`.")
      .number("increment", &AgingParameters::increment, {0.0, 10.0, true, false}, "steps",
              "added to each particle's age per step")
      .number("horizon", &AgingParameters::horizon, Range::nonNegative(), "m",
              "a length; 0 selects the support radius h")
      .derived([](AgingParameters& p, const SphParameters& sph) {
        if (p.horizon == 0.0) p.horizon = sph.support_radius;
      });
}

Pipeline makeAgingPipeline(SimulationState& state) {
  state.liquid.declare(kAge);
  const double increment = state.components.get<AgingParameters>().increment;
  state.fields.add(StepCounter{{"newborn_particles", "1", "particles of age 1 after the step"},
                               [](const SimulationState& s) {
                                 const std::vector<double>& age = s.liquid.field(kAge);
                                 return static_cast<double>(
                                     std::count(age.begin(), age.end(), 1.0));
                               }});
  Pipeline p;
  appendSphForceStages(p, state);
  appendSphIntegrationStages(p, state);
  p.append({"aging", TimingColumn::kSphSolver, [increment](SimulationState& s) {
              for (double& a : s.liquid.field(kAge)) a += increment;
            }});
  return p;
}
// ---- end of the variant ----------------------------------------------------------------------

VariantRegistry registryWithAging() {
  VariantRegistry r = makeDefaultRegistry();
  r.add({"aging",
         "aging",
         "WCSPH that counts each particle's age in steps",
         makeAgingPipeline,
         {agingSection().section()}});
  return r;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// Steps `sim` n times and counts, per id, the steps it was present after.
void stepAndCount(Simulation& sim, int n, std::map<std::uint32_t, double>& seen) {
  for (int k = 0; k < n; ++k) {
    sim.step();
    for (const std::uint32_t id : sim.state().liquid.id) seen[id] += 1.0;
  }
}

void expectAgesAreTheOracles(const LiquidParticles& f,
                             const std::map<std::uint32_t, double>& seen) {
  const std::vector<double>& age = f.field(kAge);
  ASSERT_EQ(age.size(), f.size());
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(age[i], seen.at(f.id[i])) << "slot " << i;
}

TEST(OwnVariant, ItsFieldFollowsResortRemovalAndInjection) {
  Simulation sim(loadSceneFile(test::scenePath("cylinder_static_quick")), "aging",
                 registryWithAging(), 1);
  const std::size_t start = sim.state().liquid.size();
  std::map<std::uint32_t, double> seen;
  stepAndCount(sim, 39, seen);
  const SimulationState& s = sim.state();
  // Injected particles are younger than the rest before the re-sort at step 40, so a permutation
  // that lost the field would mix ages there.
  ASSERT_GT(s.channel->injected, 0u);
  ASSERT_GT(s.channel->removed, 0u);
  stepAndCount(sim, 6, seen);
  expectAgesAreTheOracles(s.liquid, seen);
  std::size_t newborn = 0;
  for (const std::uint32_t id : s.liquid.id) newborn += seen.at(id) == 1.0;
  EXPECT_EQ(s.fields.findCounter("newborn_particles")->value(s), static_cast<double>(newborn));
  EXPECT_EQ(s.liquid.size(), start + s.channel->injected - s.channel->removed);
}

TEST(OwnVariant, OutputAndSidecarCarryItsFieldAndCounter) {
  const std::string path = tempPath("wake_own_variant.h5");
  Simulation sim(loadSceneFile(test::scenePath("cylinder_static_quick")), "aging",
                 registryWithAging(), 1);
  {
    Hdf5Output out(path, sim, "test");
    RunLimits limits;
    limits.steps = 40;
    limits.output_interval = 1e9;  // frames at the start and the end only
    ASSERT_EQ(runSimulation(sim, out, limits, nullptr).status, RunStatus::kCompleted);
  }
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::DataSet age = f.openDataSet("/frames/000001/age_steps");
  hsize_t rows = 0;
  age.getSpace().getSimpleExtentDims(&rows);
  ASSERT_EQ(rows, sim.state().liquid.size());
  std::vector<double> ages(rows);
  age.read(ages.data(), H5::PredType::NATIVE_DOUBLE);
  std::vector<std::uint32_t> ids(rows);
  f.openDataSet("/frames/000001/id").read(ids.data(), H5::PredType::NATIVE_UINT32);
  // Frame rows are sorted by id; the state's are in slot order.
  std::map<std::uint32_t, double> by_id;
  const LiquidParticles& fl = sim.state().liquid;
  for (std::size_t i = 0; i < fl.size(); ++i) by_id[fl.id[i]] = fl.field(kAge)[i];
  for (hsize_t k = 0; k < rows; ++k) ASSERT_EQ(ages[k], by_id.at(ids[k])) << "row " << k;
  EXPECT_EQ(*std::max_element(ages.begin(), ages.end()), 40.0);
  std::string unit;
  H5::Attribute a = age.openAttribute("unit");
  a.read(a.getStrType(), unit);
  EXPECT_EQ(unit, "1");

  H5::DataSet newborn = f.openDataSet("/steps/newborn_particles");
  newborn.getSpace().getSimpleExtentDims(&rows);
  ASSERT_EQ(rows, 40u);
  std::vector<double> counts(rows);
  newborn.read(counts.data(), H5::PredType::NATIVE_DOUBLE);
  std::vector<double> liquid(rows);
  f.openDataSet("/steps/liquid_count").read(liquid.data(), H5::PredType::NATIVE_DOUBLE);
  EXPECT_EQ(counts.front(), liquid.front());  // after step 1 every particle is of age 1
  EXPECT_EQ(counts.back(), static_cast<double>(std::count(ages.begin(), ages.end(), 1.0)));

  std::ifstream xmf(std::filesystem::path(path).replace_extension(".xmf"));
  std::stringstream text;
  text << xmf.rdbuf();
  EXPECT_NE(text.str().find("Attribute Name=\"age_steps\""), std::string::npos);
  EXPECT_NE(text.str().find(":/frames/000001/age_steps<"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(OwnVariant, CheckpointRestoresItsFieldAndOtherVariantsRefuseIt) {
  const SceneConfig scene = loadSceneFile(test::scenePath("cylinder_static_quick"));
  Simulation full(scene, "aging", registryWithAging(), 1);
  std::map<std::uint32_t, double> seen;
  stepAndCount(full, 25, seen);
  const std::string path = tempPath("wake_own_variant.ckpt");
  writeCheckpoint(path, makeCheckpoint(full, 1.0, 1.0));
  const Checkpoint c = readCheckpoint(path);
  EXPECT_EQ(c.liquidColumn<double>("age_steps"), full.state().liquid.field(kAge));

  Simulation resumed(scene, "aging", registryWithAging(), 1);
  restoreCheckpoint(c, resumed.state());
  std::map<std::uint32_t, double> seen_after = seen;
  stepAndCount(full, 20, seen);
  stepAndCount(resumed, 20, seen_after);
  expectAgesAreTheOracles(resumed.state().liquid, seen_after);
  EXPECT_EQ(resumed.state().liquid.field(kAge), full.state().liquid.field(kAge));
  EXPECT_EQ(resumed.state().liquid.position, full.state().liquid.position);

  // Plain WCSPH does not declare the field: the checkpoint does not fit it, and says why.
  Simulation plain(scene, "wcsph", makeDefaultRegistry(), 1);
  try {
    restoreCheckpoint(c, plain.state());
    FAIL() << "restored an aging checkpoint into plain WCSPH";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("liquid fields"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Loads the quick cylinder with `overrides` and the registry's sections.
SceneConfig agingScene(const std::vector<std::string>& overrides) {
  return loadSceneFile(test::scenePath("cylinder_static_quick"), overrides,
                       registryWithAging().sections());
}

// The SceneError of loading with `overrides` and `sections`, or "" if it loads.
std::string loadError(const std::vector<std::string>& overrides,
                      const std::vector<SceneSection>& sections) {
  try {
    loadSceneFile(test::scenePath("cylinder_static_quick"), overrides, sections);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(OwnVariant, ItsSectionIsReadCheckedAndStoredByItsDeclarationAlone) {
  const SceneConfig plain = agingScene({});
  ASSERT_NE(plain.parameters.find<AgingParameters>(), nullptr);
  EXPECT_EQ(plain.parameters.find<AgingParameters>()->increment, 1.0);
  EXPECT_EQ(plain.resolved["aging"]["increment"], 1.0);
  // The derived default: 0 selects h, and the resolved scene records what the struct holds.
  EXPECT_EQ(plain.parameters.find<AgingParameters>()->horizon, plain.sph.support_radius);
  EXPECT_EQ(plain.resolved["aging"]["horizon"], plain.sph.support_radius);

  const SceneConfig doubled = agingScene({"aging.increment=2", "aging.horizon=3"});
  EXPECT_EQ(doubled.parameters.find<AgingParameters>()->horizon, 3.0);
  Simulation sim(doubled, "aging", registryWithAging(), 1);
  std::map<std::uint32_t, double> seen;
  stepAndCount(sim, 5, seen);
  const std::vector<double>& age = sim.state().liquid.field(kAge);
  const LiquidParticles& f = sim.state().liquid;
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(age[i], 2.0 * seen.at(f.id[i]));

  // As strict as the sections the loader knows by name.
  const std::vector<SceneSection> sections = registryWithAging().sections();
  EXPECT_NE(loadError({"aging.incremnt=2"}, sections).find("did you mean 'increment'"),
            std::string::npos);
  EXPECT_NE(loadError({"aging.increment=0"}, sections).find("must be in (0, 10], got 0"),
            std::string::npos);
  EXPECT_NE(loadError({"aging.increment=\"2\""}, sections).find("must be a number"),
            std::string::npos);
  // Without the variant registered, its section is an unknown top-level key.
  EXPECT_NE(loadError({"aging.increment=2"}, defaultSceneSections()).find("key 'aging'"),
            std::string::npos);
}

TEST(OwnVariant, VariantsShareASectionByNameAndMayNotRedeclareIt) {
  const std::vector<SceneSection> all = makeDefaultRegistry().sections();
  std::vector<std::string> names;
  for (const SceneSection& s : all) names.push_back(s.name);
  // wcsph_st and filament_st both read surface_tension, the three wake variants wake: each
  // listed once.
  EXPECT_EQ(names, (std::vector<std::string>{"wake", "surface_tension", "vorticity_confinement",
                                             "micropolar"}));
  VariantRegistry r = registryWithAging();
  SectionDeclaration<AgingParameters> other("aging", "another");
  other.number("increment", &AgingParameters::increment, Range::positive(), "steps", "");
  r.add({"aging_too",
         "aging too",
         "another section under the same name",
         makeAgingPipeline,
         {other.section()}});
  EXPECT_THROW(r.sections(), std::logic_error);
}

}  // namespace
}  // namespace wake
