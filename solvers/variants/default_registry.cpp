#include "variants/variant_registry.h"
#include "variants/wcsph_stages.h"

namespace wake {

VariantRegistry makeDefaultRegistry() {
  VariantRegistry r;
  r.add({"wcsph", "weakly compressible SPH (Becker & Teschner 2007) with Akinci 2012 boundaries",
         makeWcsphPipeline});
  return r;
}

}  // namespace wake
