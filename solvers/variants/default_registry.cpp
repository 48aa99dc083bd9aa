#include "surface/surface_tension_section.h"
#include "synthesis/wake_section.h"
#include "turbulence/micropolar_section.h"
#include "turbulence/vorticity_confinement_section.h"
#include "variants/micropolar_pipeline.h"
#include "variants/surface_tension_pipeline.h"
#include "variants/variant_registry.h"
#include "variants/vorticity_confinement_pipeline.h"
#include "variants/wake_pipelines.h"
#include "variants/wcsph_stages.h"

namespace wake {

VariantRegistry makeDefaultRegistry() {
  const SceneSection surface_tension = surfaceTensionSection().section();
  const SceneSection wake_section = wakeSection().section();
  VariantRegistry r;
  r.add({"wcsph", "WCSPH",
         "weakly compressible SPH (Becker & Teschner 2007) with Akinci 2012 boundaries",
         makeWcsphPipeline});
  r.add({"vortex_particle",
         "vortex particle method",
         "WCSPH + vortex particles (Shao et al. 2013, RECONSTRUCTED: its formulas were not "
         "available; assumptions in solvers/synthesis/vortex_particle_stages.h)",
         makeVortexParticlePipeline,
         {wake_section}});
  r.add({"filament",
         "filaments, no surface tension",
         "WCSPH + vortex filament wake synthesis (Liao et al.), the paper's variant without "
         "surface tension",
         makeFilamentPipeline,
         {wake_section}});
  r.add({"filament_st",
         "filaments + surface tension",
         "WCSPH + vortex filament wake synthesis + CSF surface tension, the paper's full method",
         makeFilamentSurfaceTensionPipeline,
         {wake_section, surface_tension}});
  r.add({"wcsph_st",
         "WCSPH + surface tension",
         "WCSPH + CSF surface tension, the surface tension stage of the filament_st variant",
         makeWcsphSurfaceTensionPipeline,
         {surface_tension}});
  r.add({"vorticity_confinement",
         "vorticity confinement",
         "WCSPH + vorticity confinement (Fedkiw et al. 2001; Macklin & Mueller 2013), a method "
         "users pick instead of wake synthesis",
         makeVorticityConfinementPipeline,
         {vorticityConfinementSection().section()}});
  r.add({"micropolar",
         "micropolar model",
         "WCSPH + the micropolar model (Bender et al. 2017): a micro-rotation per particle, "
         "a method users pick instead of wake synthesis",
         makeMicropolarPipeline,
         {micropolarSection().section()}});
  return r;
}

std::vector<SceneSection> defaultSceneSections() {
  return makeDefaultRegistry().sections();
}

}  // namespace wake
