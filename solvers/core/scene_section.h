// A scene section declared by the stages that read it, the way they declare their fields
// (core/field_info.h): one top-level object of the scene file ("micropolar": {...}) whose keys
// are the members of one parameter struct P. Each parameter gives its type, default (P{}'s
// member), allowed range or choices, unit, meaning and source. The scene loader reads and checks
// every declared section the same way, as strictly as the sections it knows by name (an unknown
// key is refused with the nearest known one), applies the section's derived defaults, and keeps
// the struct as a component (core/state_components.h) that the builder hands to the state;
// `wake-run --scene-reference` prints the declarations for docs/scene_format.md. A variant with
// parameters thus brings its section with its pipeline (variants/variant_registry.h) and
// changes nothing in the runner.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/parameter_range.h"
#include "core/sph_parameters.h"
#include "core/state_components.h"
#include "core/vec3.h"

namespace wake {

struct SimulationState;

struct SectionParameter {
  enum class Kind { kNumber, kInteger, kBoolean, kChoice };
  std::string name;
  Kind kind = Kind::kNumber;
  double default_number = 0.0;       // kNumber, kInteger
  Range range;                       // kNumber, kInteger
  bool default_boolean = false;      // kBoolean
  std::vector<std::string> choices;  // kChoice, in the order the reference lists them
  std::string default_choice;        // kChoice
  // Non-empty: a key the scene may leave out, whose value then follows from the rest of the
  // scene as this says ("h / 2"); the section's derived-defaults hook sets it. The reference
  // prints this text as the default.
  std::string derived_default;
  std::string old_name;  // "": none; else the key's former name, accepted with a notice
  std::string unit;      // SI; "1" when dimensionless, "" for choices and booleans
  std::string meaning;   // one or two sentences, for the reference
  std::string source;    // the paper and equation it comes from; "" if the harness's
};

// The values of one section as read from a scene: by key and kind, and which keys the file gave.
struct SectionValues {
  std::map<std::string, double> numbers;  // numbers and integers
  std::map<std::string, bool> booleans;
  std::map<std::string, std::string> choices;
  std::set<std::string> given;
  bool has(const std::string& key) const { return given.count(key) > 0; }
};

// What a section's derived defaults may read of the rest of the scene.
struct SectionContext {
  SphParameters sph;
  double obstacle_spacing = 0.0;  // m: the first obstacle's boundary spacing, else the scene's
  Vec3 flow_velocity{};           // v0 of the liquid relative to the obstacles, m/s
};

// Thrown by a section's derived-defaults hook when the values do not fit together; the loader
// reports it as an error of the scene file at `key`.
struct SectionError : std::invalid_argument {
  SectionError(std::string bad_key, const std::string& problem)
      : std::invalid_argument(problem), key(std::move(bad_key)) {}
  std::string key;
};

struct SceneSection {
  std::string name;     // the scene file's top-level key
  std::string meaning;  // which stages read it, for the reference
  std::vector<SectionParameter> parameters;
  // Builds the section's struct from values read (every key without a derived default
  // present), applies its derived defaults with the rest of the scene, stores it in
  // `components` (replacing one there) and returns the values it holds, derived ones included,
  // for the resolved scene. Throws SectionError naming a key whose value does not fit.
  std::function<SectionValues(const SectionValues&, const SectionContext&, StateComponents&)> store;
  // Run by the scene builder on every run of a scene, whatever its variant, once the obstacles
  // are sampled (empty for most sections): what the section derives from the built scene (the
  // body's width, say), recorded for the resolved scene on state.fields, and the per-frame
  // attributes it adds there (core/field_table.h).
  std::function<void(SimulationState&)> prepare;
};

// Declares the section of struct P, one parameter per member:
//   SectionDeclaration<P>("micropolar", "...").number("spin_viscosity", &P::spin_viscosity,
//       Range::closed(0, 10), "m^2/s", "...", "Bender et al. 2017, Eq. 5").section()
template <class P>
class SectionDeclaration {
 public:
  SectionDeclaration(std::string name, std::string meaning) {
    section_.name = std::move(name);
    section_.meaning = std::move(meaning);
  }

  SectionDeclaration& number(std::string key, double P::*member, Range range, std::string unit,
                             std::string meaning, std::string source = "") {
    SectionParameter p = described(key, std::move(unit), std::move(meaning), std::move(source));
    p.default_number = P{}.*member;
    p.range = range;
    add(
        std::move(p),
        [key, member](P& to, const SectionValues& v) {
          if (auto it = v.numbers.find(key); it != v.numbers.end()) to.*member = it->second;
        },
        [key, member](const P& from, SectionValues& v) { v.numbers[key] = from.*member; });
    return *this;
  }

  SectionDeclaration& integer(std::string key, int P::*member, Range range, std::string unit,
                              std::string meaning, std::string source = "") {
    SectionParameter p = described(key, std::move(unit), std::move(meaning), std::move(source));
    p.kind = SectionParameter::Kind::kInteger;
    p.default_number = P{}.*member;
    p.range = range;
    add(
        std::move(p),
        [key, member](P& to, const SectionValues& v) {
          if (auto it = v.numbers.find(key); it != v.numbers.end())
            to.*member = static_cast<int>(it->second);
        },
        [key, member](const P& from, SectionValues& v) { v.numbers[key] = from.*member; });
    return *this;
  }

  SectionDeclaration& boolean(std::string key, bool P::*member, std::string meaning,
                              std::string source = "") {
    SectionParameter p = described(key, "", std::move(meaning), std::move(source));
    p.kind = SectionParameter::Kind::kBoolean;
    p.default_boolean = P{}.*member;
    add(
        std::move(p),
        [key, member](P& to, const SectionValues& v) {
          if (auto it = v.booleans.find(key); it != v.booleans.end()) to.*member = it->second;
        },
        [key, member](const P& from, SectionValues& v) { v.booleans[key] = from.*member; });
    return *this;
  }

  template <class E>
  SectionDeclaration& choice(std::string key, E P::*member,
                             std::vector<std::pair<std::string, E>> options, std::string meaning,
                             std::string source = "") {
    SectionParameter p = described(key, "", std::move(meaning), std::move(source));
    p.kind = SectionParameter::Kind::kChoice;
    for (const auto& [text, value] : options) {
      p.choices.push_back(text);
      if (value == P{}.*member) p.default_choice = text;
    }
    if (p.default_choice.empty())
      throw std::logic_error("section " + section_.name + ": the default of " + key +
                             " is none of its choices");
    add(
        std::move(p),
        [key, member, options](P& to, const SectionValues& v) {
          auto it = v.choices.find(key);
          if (it == v.choices.end()) return;
          for (const auto& [name, value] : options)
            if (name == it->second) to.*member = value;
        },
        [key, member, options](const P& from, SectionValues& v) {
          for (const auto& [name, value] : options)
            if (value == from.*member) v.choices[key] = name;
        });
    return *this;
  }

  // The parameter declared last has a derived default: a scene may leave it out, and the
  // derived-defaults hook then sets it as `text` says (the reference prints `text`).
  SectionDeclaration& derivedAs(std::string text) {
    section_.parameters.back().derived_default = std::move(text);
    return *this;
  }

  // The parameter declared last was called `old_key`: a scene that uses the old name is read
  // with a notice naming the new one.
  SectionDeclaration& formerly(std::string old_key) {
    section_.parameters.back().old_name = std::move(old_key);
    return *this;
  }

  // Defaults that follow from the discretisation (a length of one support radius, say), applied
  // after the values are read; the resolved scene records what the hook leaves.
  SectionDeclaration& derived(std::function<void(P&, const SphParameters&)> hook) {
    derive_ = [hook = std::move(hook)](P& p, const SectionValues&, const SectionContext& scene) {
      hook(p, scene.sph);
    };
    return *this;
  }

  // Defaults that follow from the rest of the scene or from which keys the file gave (`given`:
  // the values read, with their `has`), and checks of values that only fit together; throws
  // SectionError naming the key at fault.
  SectionDeclaration& derivedFromScene(
      std::function<void(P&, const SectionValues& given, const SectionContext&)> hook) {
    derive_ = std::move(hook);
    return *this;
  }

  // What the section does on the built scene of every run (SceneSection::prepare).
  SectionDeclaration& prepare(std::function<void(SimulationState&)> hook) {
    section_.prepare = std::move(hook);
    return *this;
  }

  // The struct of `values`, with the derived defaults applied.
  P build(const SectionValues& values, const SectionContext& scene) const {
    P p{};
    for (const auto& set : setters_) set(p, values);
    if (derive_) derive_(p, values, scene);
    return p;
  }

  // Throws std::invalid_argument naming the section, the key and its range when a number of `p`
  // is outside its declared range: for stages built from a struct that no scene file checked.
  void check(const P& p) const {
    const SectionValues v = held(p);
    for (const SectionParameter& d : section_.parameters)
      if (d.kind == SectionParameter::Kind::kNumber && !d.range.contains(v.numbers.at(d.name)))
        throw std::invalid_argument(section_.name + "." + d.name + " must be in " +
                                    d.range.describe() + ", got " +
                                    formatNumber(v.numbers.at(d.name)));
  }

  SceneSection section() const {
    for (const SectionParameter& d : section_.parameters) {
      const bool numeric =
          d.kind == SectionParameter::Kind::kNumber || d.kind == SectionParameter::Kind::kInteger;
      if (numeric && d.derived_default.empty() && !d.range.contains(d.default_number))
        throw std::logic_error("section " + section_.name + ": the default of " + d.name +
                               " lies outside its range " + d.range.describe());
    }
    SceneSection s = section_;
    SectionDeclaration copy = *this;
    s.store = [copy](const SectionValues& values, const SectionContext& scene,
                     StateComponents& components) {
      const P p = copy.build(values, scene);
      components.get<P>() = p;
      return copy.held(p);
    };
    return s;
  }

 private:
  using Setter = std::function<void(P&, const SectionValues&)>;
  using Getter = std::function<void(const P&, SectionValues&)>;

  SectionParameter described(const std::string& key, std::string unit, std::string meaning,
                             std::string source) const {
    SectionParameter p;
    p.name = key;
    p.unit = std::move(unit);
    p.meaning = std::move(meaning);
    p.source = std::move(source);
    return p;
  }
  void add(SectionParameter p, Setter set, Getter get) {
    section_.parameters.push_back(std::move(p));
    setters_.push_back(std::move(set));
    getters_.push_back(std::move(get));
  }
  SectionValues held(const P& p) const {
    SectionValues v;
    for (const auto& get : getters_) get(p, v);
    return v;
  }

  SceneSection section_;
  std::vector<Setter> setters_;
  std::vector<Getter> getters_;
  std::function<void(P&, const SectionValues&, const SectionContext&)> derive_;
};

// The Markdown reference of `sections` (docs/scene_format.md's generated part): per section a
// heading, what reads it, and a table of key, type, allowed values, default, unit, meaning and
// source.
std::string sectionReference(const std::vector<SceneSection>& sections);

}  // namespace wake
