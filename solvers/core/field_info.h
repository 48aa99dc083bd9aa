// What a field of the simulation is, declared once by the stage or state that owns it: its name
// (the HDF5 dataset, the checkpoint entry and the Python key are this one string), its unit, one
// line of meaning, and where it goes (each frame, the checkpoint). The writers, the XDMF sidecar,
// the checkpoint and the Python binding loop over these declarations instead of naming fields.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/vec3.h"

namespace wake {

enum FieldUse : unsigned {
  kPerFrame = 1u,      // written into every output frame
  kInCheckpoint = 2u,  // saved and restored by the checkpoint (what a bit-identical resume needs)
};

struct FieldInfo {
  std::string_view name;     // the dataset, checkpoint entry and Python key; unique in its table
  std::string_view unit;     // SI; "1" for counts, flags and ids
  std::string_view meaning;  // one line, written as the dataset's "meaning" attribute
  unsigned use = kPerFrame | kInCheckpoint;
  // The name ParaView shows for a per-particle field (XDMF attribute); empty: `name`.
  std::string_view display = {};

  bool has(FieldUse u) const { return (use & u) != 0; }
  std::string_view shownName() const { return display.empty() ? name : display; }
};

// One column of values, one entry per row of its table (a liquid particle, a filament node, a
// filament, ...). Vec3 columns are (rows, 3) doubles.
using Column = std::variant<std::vector<double>, std::vector<Vec3>, std::vector<std::uint8_t>,
                            std::vector<std::uint32_t>, std::vector<std::uint64_t>>;

inline std::size_t rowsOf(const Column& c) {
  return std::visit([](const auto& v) { return v.size(); }, c);
}

// A column with its declaration: what a stage's output function returns.
struct NamedColumn {
  FieldInfo info;
  Column values;
};

// A column as a checkpoint stores it: the name it was declared with and its values.
struct StoredColumn {
  std::string name;
  Column values;
};

}  // namespace wake
