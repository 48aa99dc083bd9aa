#include "synthesis/wake_section.h"

#include <algorithm>
#include <string>

#include "core/simulation_state.h"
#include "synthesis/alternating_shedding.h"
#include "synthesis/wake_region.h"
#include "synthesis/wake_state.h"

namespace wake {
namespace {

using P = WakeParameters;

constexpr const char* kShedding = "applies to wake.emission \"shedding\" only";

// Defaults that follow from the mode, the discretisation and the first obstacle, and the keys
// that only one mode reads (the file is refused where the other mode would ignore them).
void deriveDefaults(P& w, const SectionValues& in, const SectionContext& scene) {
  const bool shedding = w.emission == P::Emission::kShedding;
  const double h = scene.sph.support_radius;
  if (shedding && in.has("emission_frequency"))
    throw SectionError(
        "emission_frequency",
        "is derived in the shedding mode (2 St |v0| / D); set wake.strouhal instead");
  if (!shedding)
    for (const char* key : {"strouhal", "shed_core_ratio", "shed_columns"})
      if (in.has(key)) throw SectionError(key, kShedding);
  if (!shedding && in.has("vortex_emission_frequency"))
    throw SectionError("vortex_emission_frequency",
                       "applies to the shedding mode; in the sections mode the vortex particles "
                       "share wake.emission_frequency");
  if (shedding && w.circulation == P::Circulation::kPaper)
    throw SectionError("circulation",
                       "\"paper\" (Eqs. 6-7) applies to wake.emission \"sections\"; the shedding "
                       "mode sheds U_e^2 / (2 f) per line");
  if (!(w.node_offset <= h))
    throw SectionError("node_offset", "must be in [0, " + formatNumber(h) + "] (at most h), got " +
                                          formatNumber(w.node_offset));
  // -1 (margin, taper) and 0 (St) mark what the shedding mode measures on the built scene.
  if (!in.has("strouhal")) w.strouhal = 0.0;
  if (!in.has("region_margin")) w.region_margin = shedding ? -1.0 : h;
  if (!in.has("region_taper")) w.region_taper = shedding ? -1.0 : 0.0;
  if (!in.has("surface_images")) w.surface_images = shedding;
  if (!in.has("section_half_width")) w.section_half_width = 0.5 * scene.obstacle_spacing;
  if (!in.has("core_radius")) w.core_radius = 0.5 * h;
  if (!in.has("slab_width"))
    w.slab_width = std::max(2.0 * w.section_half_width, 2.0 * w.core_radius);
  if (!in.has("node_spacing")) w.node_spacing = std::max(w.core_radius, 2.0 * w.section_half_width);
  if (!in.has("vortex_viscosity"))
    w.vortex_viscosity = scene.sph.dynamic_viscosity / scene.sph.rest_density;
  if (!(norm(scene.flow_velocity) > 0.0))
    throw SectionError("critical_reynolds", "wake synthesis needs a non-zero flow_velocity (v0)");
  w.flow_velocity = scene.flow_velocity;
}

// On every built run, whatever the variant: the wake state from the section, the shedding
// mode's quantities from the sampled obstacle (recorded in the resolved scene), the first
// event's time, and Cv's corners in every frame.
void prepareWake(SimulationState& state) {
  WakeState& ws = wakeState(state);
  ws.parameters = state.components.get<WakeParameters>();
  WakeParameters& w = ws.parameters;
  resolveSheddingParameters(w, state.boundary, state.sph.rest_density, state.sph.dynamic_viscosity);
  ws.next_emission_time = 1.0 / w.emission_frequency;
  if (w.emission == P::Emission::kShedding) {
    SectionValues derived;
    derived.numbers = {
        {"body_width", w.body_width},       {"emission_frequency", w.emission_frequency},
        {"strouhal", w.strouhal},           {"nominal_reynolds", w.nominal_reynolds},
        {"region_margin", w.region_margin}, {"region_taper", w.region_taper}};
    derived.booleans = {{"street", w.street}};
    state.fields.resolve("wake", derived);
  }
  // Cv as the run's obstacles stand in each frame (a towed body takes it along).
  const auto corner = [](bool upper) {
    return [upper](const SimulationState& s) -> std::vector<double> {
      const WakeParameters& p = wakeState(s).parameters;
      const Domain r = wakeRegion(s.boundary, p.flow_velocity, p.region_length, p.region_margin);
      if (isEmpty(r)) return {};
      const Vec3& x = upper ? r.max : r.min;
      return {x.x, x.y, x.z};
    };
  };
  state.fields.add(FrameAttribute{{"wake_region_min", "m", "Cv's lower corner"}, corner(false)});
  state.fields.add(FrameAttribute{{"wake_region_max", "m", "Cv's upper corner"}, corner(true)});
}

}  // namespace

SectionDeclaration<WakeParameters> wakeSection() {
  using E = P::Emission;
  using C = P::Circulation;
  using O = P::Ordering;
  using S = P::Superposition;
  using B = P::BudgetRemoval;
  using V = P::VortexParticleMethod;
  return SectionDeclaration<P>(
             "wake",
             "Optional; read by the wake variants (`filament`, `filament_st`, "
             "`vortex_particle`), which detect, emit and superpose under the same rules "
             "(`solvers/synthesis/`). Cv's corners are written into every frame of every variant, "
             "so "
             "that the variants of one scene are measured in the same region.")
      .choice("emission", &P::emission, {{"sections", E::kSections}, {"shedding", E::kShedding}},
              "how filaments are born: the paper's Fig. 3 sections, or a Karman street of "
              "vertical lines from alternating sides",
              "paper Fig. 3; the street is the harness's (docs/method.md)")
      .number("critical_reynolds", &P::critical_reynolds, Range::nonNegative(), "1",
              "Re0: a wetted obstacle particle with Re_i > Re0 is a separation point",
              "paper Eq. 4")
      .number(
          "emission_frequency", &P::emission_frequency, {0.0, 1.0e6, true, false}, "1/s",
          "f, events at k / f; sections mode only (the shedding mode derives f = 2 St |v0| / D)",
          "paper section 4.1; f = 5 in its section 6")
      .number("strouhal", &P::strouhal, {0.0, 1.0, true, false}, "1",
              "St of the street; shedding mode only")
      .derivedAs("the circular cylinder's St(Re) at the nominal Re")
      .number("shed_core_ratio", &P::shed_core_ratio, {0.0, 1.0, true, false}, "1",
              "a shed line's core radius over D (at least 2 core_radius); shedding mode only")
      .boolean("shed_columns", &P::shed_columns,
               "a shed line moves as a column (its wet nodes' mean SPH velocity plus its own "
               "induced velocity), so it stays vertical; false: each node with the SPH velocity "
               "where it is; shedding mode only")
      .number("max_segment_length", &P::max_segment_length, Range::positive(), "m",
              "Ld: a segment longer than this at birth is switched off for good", "paper Eq. 5")
      .number("region_length", &P::region_length, Range::positive(), "m",
              "Lc, Cv's length behind the obstacles along v0",
              "paper section 4.2; Lc = 15 in its section 6")
      .number("region_margin", &P::region_margin, Range::nonNegative(), "m",
              "added on every side of Cv's cross-section and upstream")
      .derivedAs("h; shedding mode: 1.5 D")
      .number("region_taper", &P::region_taper, Range::nonNegative(), "m",
              "u' ramps to 0 (C1) over this distance inside Cv's horizontal faces; 0 cuts it (the "
              "paper)")
      .derivedAs("0; shedding mode: D")
      .boolean("surface_images", &P::surface_images,
               "u' and the filaments' motion include their images in the floor and the free "
               "surface")
      .derivedAs("true in the shedding mode, false in the sections mode")
      .number("section_half_width", &P::section_half_width, Range::positive(), "m",
              "d0: a section takes the obstacle particles within d0 of plane alpha", "paper Fig. 3")
      .derivedAs("half the first obstacle's spacing (without obstacles, of the liquid's)")
      .number("core_radius", &P::core_radius, Range::positive(), "m",
              "delta, core of filaments and vortex particles (Rosenhead-Moore)", "paper Eq. 10")
      .derivedAs("h / 2")
      .number("slab_width", &P::slab_width, Range::positive(), "m",
              "width of the alpha-slabs an event bins separation points into (one filament per "
              "slab)")
      .derivedAs("max(2 section_half_width, 2 core_radius)")
      .number("node_spacing", &P::node_spacing, Range::positive(), "m",
              "sampled sections are thinned to it, stretched filaments refined back to it")
      .derivedAs("max(core_radius, 2 section_half_width)")
      .number("node_offset", &P::node_offset, Range::nonNegative(), "m",
              "filament nodes are moved this far off the wall along the boundary normals' "
              "horizontal part; at most h")
      .formerly("vertex_offset")
      .choice("circulation", &P::circulation, {{"physical", C::kPhysical}, {"paper", C::kPaper}},
              "physical: the shed vorticity flux U_e^2 / (2 f); paper: Eqs. 6-7 literally "
              "(sections mode only)",
              "paper Eqs. 6-7")
      .number("paper_scale", &P::paper_scale, Range::positive(), "1",
              "factor on Eqs. 6-7's circulation", "paper Eq. 7")
      .number("paper_core_speed", &P::paper_core_speed, Range::nonNegative(), "|v0|",
              "paper circulation: limited to 4 pi delta paper_core_speed |v0| (a deviation: Eq. 7 "
              "as printed sends the quick cylinder's liquid past c at the first event); 0: no "
              "limit")
      .choice("ordering", &P::ordering, {{"angle", O::kAngle}, {"chain", O::kChain}},
              "a section's nodes ordered by angle about its centroid, or by nearest-neighbour "
              "chaining from the separation point")
      .choice("biot_savart", &P::exact_segment, {{"midpoint", false}, {"exact_segment", true}},
              "Eq. 10 by the paper's midpoint rule, or the exact straight-segment formula",
              "paper Eq. 10")
      .boolean("self_induction", &P::self_induction,
               "filament nodes also move with the filaments' own induced velocity")
      .choice("superposition", &P::superposition,
              {{"replace", S::kReplace}, {"accumulate", S::kAccumulate}},
              "replace: v <- v - u'_previous + u'_now, u' never accumulates; accumulate: Eq. 9 "
              "read as an increment",
              "paper Eq. 9")
      .integer("evaluation_interval", &P::evaluation_interval, Range::closed(1, 1000), "steps",
               "u' evaluated every this many steps (and at every event)")
      .number("evaluation_spacing", &P::evaluation_spacing, Range::nonNegative(), "m",
              "0: u' at every liquid particle in Cv; > 0: on a lattice of this spacing, "
              "interpolated")
      .number("opening_angle", &P::opening_angle, {0.0, 1.0, false, true}, "1",
              "theta of the Barnes-Hut tree (second-order far field) for the Biot-Savart sums; 0: "
              "every element directly")
      .number("element_budget", &P::element_budget, Range::nonNegative(),
              "per liquid particle in Cv",
              "wake elements alive are at most this many per liquid particle in Cv; 0: no bound "
              "(the paper)")
      .choice("budget_removal", &P::budget_removal,
              {{"longest", B::kLongest}, {"oldest", B::kOldest}},
              "which filaments go first beyond the budget (vortex particles: oldest first)")
      .number("vortex_emission_frequency", &P::vortex_emission_frequency, {0.0, 1.0e6, true, false},
              "1/s",
              "`vortex_particle`, shedding mode only: the baseline's own emission clock, where "
              "Eq. 4 finds separation on both sides at once (in the sections mode it shares "
              "emission_frequency)",
              "the paper's comparison ran every method at its f = 5")
      .number("vortex_half_life", &P::vortex_half_life, Range::positive(), "s",
              "`vortex_particle`: half-life of |omega_p|", "Shao et al. 2013, reconstructed")
      .choice(
          "vortex_particle_method", &P::vortex_particle_method,
          {{"baseline", V::kBaseline}, {"full", V::kFull}},
          "`vortex_particle`: the reconstruction of Shao et al. 2013, or a full vortex particle "
          "method (mutual induction, stretching by the total field, strength exchange)")
      .number("vortex_viscosity", &P::vortex_viscosity, Range::nonNegative(), "m^2/s",
              "`full`: nu of the strength exchange")
      .derivedAs("fluid.dynamic_viscosity / fluid.rest_density")
      .derivedFromScene(deriveDefaults)
      .prepare(prepareWake);
}

}  // namespace wake
