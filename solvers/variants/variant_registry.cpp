#include "variants/variant_registry.h"

#include <algorithm>
#include <stdexcept>

namespace wake {

void VariantRegistry::add(VariantInfo info) {
  for (const VariantInfo& v : variants_)
    if (v.name == info.name)
      throw std::invalid_argument("variant '" + info.name + "' registered twice");
  variants_.push_back(std::move(info));
}

const VariantInfo& VariantRegistry::find(const std::string& name) const {
  auto it = std::find_if(variants_.begin(), variants_.end(),
                         [&](const VariantInfo& v) { return v.name == name; });
  if (it != variants_.end()) return *it;
  std::string known;
  for (const VariantInfo& v : variants_) known += (known.empty() ? "" : ", ") + v.name;
  throw std::invalid_argument("unknown variant '" + name + "' (known: " + known + ")");
}

std::vector<std::string> VariantRegistry::names() const {
  std::vector<std::string> out;
  for (const VariantInfo& v : variants_) out.push_back(v.name);
  return out;
}

}  // namespace wake
