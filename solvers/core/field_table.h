// What a variant's stages write besides the liquid's per-particle fields (those are declared on
// LiquidParticles, core/particle_fields.h): per-step counters (one column each in the output's
// step table), per-frame element groups (e.g. the filaments: a subgroup of every frame, with
// rows of their own), per-frame attributes, and the values derived while the run was built that
// the resolved scene records. The variant's pipeline factory (or a scene section's prepare hook,
// core/scene_section.h) declares them on SimulationState::fields; the HDF5 writer, the
// checkpoint and the Python binding loop over them, so no writer names a stage or a variant.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/field_info.h"
#include "core/scene_section.h"

namespace wake {

struct SimulationState;

// A number per step, e.g. the filaments alive after it.
struct StepCounter {
  FieldInfo info;  // `use` is not read: every counter goes into the step table
  std::function<double(const SimulationState&)> value;
};

// Elements that a stage keeps in the state with rows of their own (filament nodes, vortex
// particles), written as a subgroup of each frame.
struct ElementGroup {
  std::string name;  // the frame's subgroup, e.g. "filaments"; "" for the frame group itself
  // The group's columns as of `state` (copies). Columns marked kPerFrame are written into every
  // frame, kInCheckpoint ones into the checkpoint.
  std::function<std::vector<NamedColumn>(const SimulationState&)> columns;
  // Rebuilds the elements from the checkpoint's columns of the group (those marked
  // kInCheckpoint, by name). Throws std::invalid_argument naming what does not fit. Empty for a
  // group without checkpointed columns.
  std::function<void(SimulationState&, const std::vector<StoredColumn>&)> restore;
};

// Numbers written as an attribute of every frame (e.g. a corner of the wake region, m). A frame
// in which `value` returns nothing has no such attribute.
struct FrameAttribute {
  FieldInfo info;  // `use` is not read: attributes go into frames only
  std::function<std::vector<double>(const SimulationState&)> value;
};

class FieldTable {
 public:
  // A second declaration of the same name replaces the first (a pipeline built twice on one
  // state declares everything twice).
  void add(StepCounter counter);
  void add(ElementGroup group);
  void add(FrameAttribute attribute);

  // Values of scene section `section` derived while the run was built (the body's width, a
  // clock a variant keeps), which the resolved scene records over the values read; merged key
  // by key with earlier ones.
  void resolve(const std::string& section, const SectionValues& values);

  const std::vector<StepCounter>& counters() const { return counters_; }
  const std::vector<ElementGroup>& groups() const { return groups_; }
  const std::vector<FrameAttribute>& frameAttributes() const { return attributes_; }
  const std::map<std::string, SectionValues>& resolved() const { return resolved_; }
  const StepCounter* findCounter(std::string_view name) const;
  const ElementGroup* findGroup(std::string_view name) const;

 private:
  std::vector<StepCounter> counters_;
  std::vector<ElementGroup> groups_;
  std::vector<FrameAttribute> attributes_;
  std::map<std::string, SectionValues> resolved_;
};

// The column called `name` of a stored group, or throws std::invalid_argument naming it. For the
// restore functions of element groups.
template <class T>
const std::vector<T>& storedColumn(const std::vector<StoredColumn>& columns,
                                   std::string_view name) {
  for (const StoredColumn& c : columns)
    if (c.name == name) {
      if (const auto* v = std::get_if<std::vector<T>>(&c.values)) return *v;
      throw std::invalid_argument("column '" + std::string(name) + "' has another value type");
    }
  throw std::invalid_argument("no column '" + std::string(name) + "'");
}

}  // namespace wake
