#include "variants/surface_tension_pipeline.h"
#include "variants/variant_registry.h"
#include "variants/wcsph_stages.h"

namespace wake {

VariantRegistry makeDefaultRegistry() {
  VariantRegistry r;
  r.add({"wcsph", "weakly compressible SPH (Becker & Teschner 2007) with Akinci 2012 boundaries",
         makeWcsphPipeline});
  r.add({"wcsph_st",
         "WCSPH + CSF surface tension, the surface tension stage of the filament_st variant",
         makeWcsphSurfaceTensionPipeline});
  return r;
}

}  // namespace wake
