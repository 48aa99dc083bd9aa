#include "core/field_table.h"

#include <algorithm>

namespace wake {
namespace {

template <class T, class Name>
void addOrReplace(std::vector<T>& items, T item, Name name) {
  const auto same =
      std::find_if(items.begin(), items.end(), [&](const T& x) { return name(x) == name(item); });
  if (same != items.end()) {
    *same = std::move(item);
  } else {
    items.push_back(std::move(item));
  }
}

}  // namespace

void FieldTable::add(StepCounter counter) {
  addOrReplace(counters_, std::move(counter), [](const StepCounter& c) { return c.info.name; });
}

void FieldTable::add(ElementGroup group) {
  addOrReplace(groups_, std::move(group), [](const ElementGroup& g) { return g.name; });
}

void FieldTable::add(FrameAttribute attribute) {
  addOrReplace(attributes_, std::move(attribute),
               [](const FrameAttribute& a) { return a.info.name; });
}

void FieldTable::resolve(const std::string& section, const SectionValues& values) {
  SectionValues& held = resolved_[section];
  for (const auto& [key, v] : values.numbers) held.numbers.insert_or_assign(key, v);
  for (const auto& [key, v] : values.booleans) held.booleans.insert_or_assign(key, v);
  for (const auto& [key, v] : values.choices) held.choices.insert_or_assign(key, v);
}

const StepCounter* FieldTable::findCounter(std::string_view name) const {
  for (const StepCounter& c : counters_)
    if (c.info.name == name) return &c;
  return nullptr;
}

const ElementGroup* FieldTable::findGroup(std::string_view name) const {
  for (const ElementGroup& g : groups_)
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace wake
