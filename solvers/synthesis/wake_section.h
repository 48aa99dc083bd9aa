// The scene's "wake" section (core/scene_section.h), read by the wake variants (`filament`,
// `filament_st`, `vortex_particle`): every WakeParameters key with its range, default, unit,
// meaning and source, the defaults derived from the rest of the scene, and what the section does
// on every built run (prepare): the shedding mode's quantities measured on the sampled obstacle
// (D, the nominal Re, St(Re), f, Cv's margin and taper), the wake state they start, and Cv's
// corners as attributes of every frame, so that every variant of one scene, wake or not, is
// measured in the same region.
#pragma once

#include "core/scene_section.h"
#include "synthesis/wake_parameters.h"

namespace wake {

SectionDeclaration<WakeParameters> wakeSection();

}  // namespace wake
