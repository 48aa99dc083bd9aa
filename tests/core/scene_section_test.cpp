// core/scene_section.h: a declared section's defaults are its struct's, values build the struct
// (with the derived defaults), the held values come back for the resolved scene, out-of-range
// structs are refused naming the key and range, and the reference prints each key once.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/scene_section.h"
#include "core/state_components.h"

namespace wake {
namespace {

struct Knobs {
  enum class Mode { kFast, kExact };
  double gain = 0.5;
  double length = 0.0;  // 0 selects the support radius
  Mode mode = Mode::kExact;
};

SectionDeclaration<Knobs> knobs() {
  return SectionDeclaration<Knobs>("knobs", "read by no variant")
      .number("gain", &Knobs::gain, Range::closed(0.0, 2.0), "1", "how much | of it", "Eq. 1")
      .number("length", &Knobs::length, Range::nonNegative(), "m", "0 selects h")
      .choice("mode", &Knobs::mode, {{"fast", Knobs::Mode::kFast}, {"exact", Knobs::Mode::kExact}},
              "which path")
      .derived([](Knobs& k, const SphParameters& sph) {
        if (k.length == 0.0) k.length = sph.support_radius;
      });
}

TEST(SceneSection, DefaultsAreTheStructsAndValuesBuildIt) {
  const SceneSection s = knobs().section();
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(s.parameters[0].default_number, 0.5);
  EXPECT_EQ(s.parameters[2].default_choice, "exact");
  EXPECT_EQ(s.parameters[2].choices, (std::vector<std::string>{"fast", "exact"}));

  SphParameters sph;
  sph.support_radius = 0.25;
  SectionValues v;
  v.numbers = {{"gain", 1.5}, {"length", 0.0}};
  v.choices = {{"mode", "fast"}};
  StateComponents c;
  const SectionValues held = s.store(v, {sph, 0.1, {}}, c);
  ASSERT_NE(c.find<Knobs>(), nullptr);
  EXPECT_EQ(c.find<Knobs>()->gain, 1.5);
  EXPECT_EQ(c.find<Knobs>()->mode, Knobs::Mode::kFast);
  EXPECT_EQ(c.find<Knobs>()->length, 0.25);    // derived from h
  EXPECT_EQ(held.numbers.at("length"), 0.25);  // and recorded so
  EXPECT_EQ(held.choices.at("mode"), "fast");

  v.numbers["length"] = 3.0;  // given: the hook leaves it
  s.store(v, {sph, 0.1, {}}, c);
  EXPECT_EQ(c.find<Knobs>()->length, 3.0);
}

TEST(SceneSection, CheckRefusesAStructOutsideItsRangesNamingTheKey) {
  Knobs k;
  EXPECT_NO_THROW(knobs().check(k));
  k.gain = 2.5;
  try {
    knobs().check(k);
    FAIL() << "accepted gain 2.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "knobs.gain must be in [0, 2], got 2.5");
  }
}

TEST(SceneSection, ADefaultOutsideItsRangeIsADeclarationError) {
  EXPECT_THROW(SectionDeclaration<Knobs>("bad", "")
                   .number("gain", &Knobs::gain, Range::closed(1.0, 2.0), "1", "")
                   .section(),
               std::logic_error);
  // A derived default may lie outside: the hook sets the value.
  EXPECT_NO_THROW(SectionDeclaration<Knobs>("ok", "")
                      .number("gain", &Knobs::gain, Range::closed(1.0, 2.0), "1", "")
                      .derivedAs("twice the spacing")
                      .section());
}

// Integers, booleans, keys with a derived default (absent: the hook decides, with the rest of the
// scene), a renamed key, and a hook that refuses values that do not fit together, naming the key.
struct Gears {
  int passes = 2;
  bool fast_path = false;
  double width = 0.0;  // derived: twice the obstacle spacing
  double speed = 0.0;  // v0's magnitude, from the scene
};

SectionDeclaration<Gears> gears() {
  return SectionDeclaration<Gears>("gears", "read by no variant")
      .integer("passes", &Gears::passes, Range::closed(1, 9), "1", "how many")
      .boolean("fast_path", &Gears::fast_path, "take the short cut")
      .number("width", &Gears::width, Range::positive(), "m", "how wide")
      .derivedAs("twice the obstacle spacing")
      .formerly("breadth")
      .derivedFromScene([](Gears& g, const SectionValues& in, const SectionContext& scene) {
        if (!in.has("width")) g.width = 2.0 * scene.obstacle_spacing;
        if (g.fast_path && g.passes > 1) throw SectionError("passes", "must be 1 with fast_path");
        g.speed = norm(scene.flow_velocity);
      });
}

TEST(SceneSection, IntegersBooleansAndDerivedDefaultsFollowTheScene) {
  const SceneSection s = gears().section();
  EXPECT_EQ(s.parameters[0].kind, SectionParameter::Kind::kInteger);
  EXPECT_EQ(s.parameters[1].kind, SectionParameter::Kind::kBoolean);
  EXPECT_EQ(s.parameters[2].old_name, "breadth");
  const SectionContext scene{SphParameters{}, 0.05, {3.0, 4.0, 0.0}};
  StateComponents c;
  SectionValues v;
  v.numbers = {{"passes", 3}};
  v.booleans = {{"fast_path", false}};
  v.given = {"passes"};
  SectionValues held = s.store(v, scene, c);
  EXPECT_EQ(c.find<Gears>()->passes, 3);
  EXPECT_DOUBLE_EQ(c.find<Gears>()->width, 0.1);  // absent: from the obstacle spacing
  EXPECT_DOUBLE_EQ(c.find<Gears>()->speed, 5.0);
  EXPECT_DOUBLE_EQ(held.numbers.at("width"), 0.1);
  EXPECT_EQ(held.booleans.at("fast_path"), false);

  v.numbers["width"] = 0.7;
  v.given.insert("width");
  s.store(v, scene, c);
  EXPECT_DOUBLE_EQ(c.find<Gears>()->width, 0.7);  // given: kept

  v.booleans["fast_path"] = true;
  try {
    s.store(v, scene, c);
    FAIL() << "accepted fast_path with 3 passes";
  } catch (const SectionError& e) {
    EXPECT_EQ(e.key, "passes");
    EXPECT_EQ(std::string(e.what()), "must be 1 with fast_path");
  }

  const std::string md = sectionReference({s});
  EXPECT_NE(md.find("| `passes` | integer | [1, 9] | 2 | 1 | how many |  |"), std::string::npos);
  EXPECT_NE(
      md.find("| `fast_path` | boolean | `true` \\| `false` | `false` |  | take the short cut |"),
      std::string::npos);
  EXPECT_NE(md.find("| `width` | number | (0, inf) | derived: twice the obstacle spacing | m | how "
                    "wide (formerly `breadth`"),
            std::string::npos);
}

TEST(SceneSection, ReferenceHasOneRowPerKeyWithCellsEscaped) {
  const std::string md = sectionReference({knobs().section()});
  EXPECT_NE(md.find("## knobs\n\nread by no variant\n"), std::string::npos);
  EXPECT_NE(md.find("| `gain` | number | [0, 2] | 0.5 | 1 | how much \\| of it | Eq. 1 |"),
            std::string::npos);
  EXPECT_NE(md.find("| `mode` | choice | `fast` \\| `exact` | `exact` |  | which path |  |"),
            std::string::npos);
  EXPECT_NE(md.find("| `length` | number | [0, inf) | 0 | m | 0 selects h |  |"),
            std::string::npos);
}

}  // namespace
}  // namespace wake
