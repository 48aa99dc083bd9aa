// Parameters of the turbulent wake synthesis (paper sections 4-5, Eqs. 4-10; the choices in
// docs/method_choices.md), shared by the filament and vortex particle variants so that they detect,
// emit and superpose under identical rules. SI units. The scene's optional "wake" section sets
// them; the loader resolves the 0 = "derived" defaults, so a state never holds a 0 there.
#pragma once

#include <cstdint>

#include "core/vec3.h"

namespace wake {

struct WakeParameters {
  // How filaments are born (docs/method_choices.md, "Shedding mode").
  //  kSections: the paper's Fig. 3 literally: at every event k / f, one closed loop per alpha-slab
  //    holding a separation point, sampled on the obstacle's section through it (two wall legs
  //    and a bottom chord, born on both sides at once: a standing eddy pair).
  //  kShedding: a Karman street. Events at k / f with f = 2 f_s, f_s = St |v0| / D (two per
  //    shedding period), alternating between the two sides of each obstacle; each event sheds
  //    one vertical vortex line per obstacle from the floor to the surface, one shed core radius
  //    off the body's shoulder on that side (in the separated shear layer), with the whole
  //    circulation the shear layer sheds in half a period, U_e^2 / (2 f). Lines are mirrored in
  //    the floor and the free surface (no flow through either) and move with the SPH velocity
  //    plus the induced velocity of all lines and their images (synthesis/alternating_shedding.h).
  enum class Emission { kSections, kShedding };
  Emission emission = Emission::kSections;
  // St of the shedding mode. 0: derived at build time from the nominal Reynolds number by the
  // circular cylinder's St(Re) (synthesis/strouhal_relation.h); > 0: the scene's wake.strouhal.
  double strouhal = 0.0;
  // D, m: the first obstacle's width across v0 (horizontal), measured on its boundary particles
  // at build time; 0 until then. Sets f_s and the shedding mode's derived lengths.
  double body_width = 0.0;
  // rho0 |v0| D / mu with the scene's fluid.dynamic_viscosity: the Re of the flow the scene
  // stands for (resolved at build time in the shedding mode; 0 until then).
  double nominal_reynolds = 0.0;
  // Shedding mode: whether events shed lines, true where nominal_reynolds reaches the onset of
  // shedding (kSheddingOnsetReynolds): below it a cylinder's wake is steady, so nothing is
  // synthesised. Eq. 4's Re0 does not gate the street: the street is what the scene's Re
  // implies, not what the coarse liquid's local Re_i happens to reach.
  bool street = true;
  // Shedding mode: core radius of a shed line, as a fraction of D, at least 2 core_radius (h by
  // default; synthesis/alternating_shedding.h shedCoreRadius: the SPH cancels a thinner core). A
  // street's vortices are of order D / 4 across a few diameters behind the body.
  double shed_core_ratio = 0.25;
  // Shedding mode: a line moves as a column, every node with the mean SPH velocity of the
  // line's wet nodes plus its own induced velocity, so it stays vertical as its images assume.
  // false: each node with the SPH velocity where it is; the channel's vertical shear (slow
  // liquid at the floor) then lays the lines down along the flow within seconds (README).
  bool shed_columns = true;
  // m: u' is multiplied by a C1 ramp (3 q^2 - 2 q^3, q = distance inside Cv's face / taper) near
  // Cv's faces across the horizontal directions, so that u' fades out instead of being cut
  // (a cut is a sheet of divergence that pressure removes). 0: cut (the paper). Shedding mode
  // default: D, with region_margin 1.5 D, so u' is whole within D of the body's axis.
  double region_taper = 0.0;
  // Whether u' and the filaments' own motion include the mirror images of every filament in the
  // floor and in the horizontal plane through its highest node (two reflections each side).
  // On in the shedding mode, off in the sections mode (the paper has none).
  bool surface_images = false;

  // Re0 of Eq. 4: a wetted obstacle particle with Re_i > Re0 is a separation point.
  double critical_reynolds = 2500.0;
  // f, emission events per second of simulated time (the paper's f = 5); events at k / f, k >= 1.
  double emission_frequency = 5.0;
  // Ld of Eq. 5, m: a filament segment longer than this at birth is switched off for good.
  double max_segment_length = 0.6;
  // Lc, m: length of the wake formation region Cv behind the obstacles along v0.
  double region_length = 15.0;
  // m, added on every side of Cv's cross-section (and upstream) beyond the obstacles' bounds, so
  // that the liquid touching the obstacle is inside. Scene default: h.
  double region_margin = 0.0;
  // d0, m: a section takes the obstacle particles within d0 of plane alpha; the alpha-slabs of an
  // emission event are 2 d0 wide. Scene default: half the first obstacle's boundary spacing.
  double section_half_width = 0.0;
  // m: filament nodes are placed this far off the wall along the horizontal part of the
  // boundary particles' outward normals (0: on the section particles themselves, Fig. 3
  // literally; cap particles with nearly vertical normals stay on the wall). Scene default: 0.
  double node_offset = 0.0;
  // m: width of the alpha-slabs an emission event bins the separation points into (at most one
  // filament per slab). Scene default: max(2 d0, 2 delta). 2 d0 is the paper's literal reading;
  // with d0 = half the boundary spacing, the 4.8 m paper bunny then emits 75 filaments per
  // event, loops 0.125 m apart whose 0.25 m cores overlap, and wake synthesis cost 11x the SPH
  // step after 2.5 s. Slabs of one core diameter keep neighbouring loops distinct.
  double slab_width = 0.0;
  // The slab width in use: slab_width, or 2 d0 when it is 0 (a state built without the loader).
  double slabWidth() const { return slab_width > 0.0 ? slab_width : 2.0 * section_half_width; }
  // m: a sampled section keeps a node only where the polygon has moved this far since the last
  // kept node (greedy, segments <= node_spacing unless two neighbours are farther apart), and
  // advected filaments are refined back to it as they stretch. Scene default: max(delta, 2 d0):
  // delta is the longest segment the midpoint rule resolves (validation/vortex_ring), 2 d0 the
  // section's own particle spacing, below which thinning and refining would only add nodes
  // (with delta = 1e-9 m, refining to delta would split every segment a hundred million times).
  double node_spacing = 0.0;
  // delta, m: core radius of filaments and vortex particles (Rosenhead-Moore / blob kernel).
  // Scene default: h / 2.
  double core_radius = 0.0;

  // How a filament's circulation is set.
  //  kPaper: Eqs. 6-7 literally (up to paper_core_speed's limit below),
  //    Gamma = paper_scale * |omega_s| pi delta^2 with
  //    omega_s = Re_s (n_s x v_j) |d_sj| / (W(d_sj, h) V_s). Not dimensionally consistent
  //    (Gamma in m^4/s); its size depends on the units, hence the scale factor.
  //  kPhysical: the vorticity flux shed by a separating boundary layer during one emission
  //    period, Gamma = U_e^2 / (2 f), U_e = |v_bar_s| the mean liquid speed relative to the
  //    obstacle within h of s. The filaments one obstacle emits in one event share it (1/n each):
  //    its shear layer sheds that much per period however many alpha-slabs it crosses.
  enum class Circulation { kPhysical, kPaper };
  Circulation circulation = Circulation::kPhysical;
  double paper_scale = 1.0;
  // kPaper: Gamma = min(Eq. 7, 4 pi delta paper_core_speed |v0|), the limit being the
  // circulation whose core (a straight Rosenhead-Moore line's peak, Gamma / (4 pi delta)) turns
  // at paper_core_speed |v0|. A deviation from the paper: as printed, Eq. 7 gives 930 to
  // 8.6e12 m^4/s on the quick cylinder and the first event sends the liquid past c. 0.1 is the
  // largest of 1, 0.5, 0.25, 0.1 at which the liquid stays below c / 4 (density error about
  // Mach^2, 6 %) on the quick cylinder (16 s) and the paper one (measured to 5 s): at 0.25 the
  // paper cylinder's reaches 13 m/s, at 0.5 the quick one's 11.7 m/s, at 1 a splash leaves the
  // quick one's domain at 1.8 s. 0: no limit, Eqs. 6-7 as printed.
  double paper_core_speed = 0.1;

  // How a section's nodes are ordered into a closed polygon.
  //  kAngle: by angle around the section's centroid in plane alpha (star-shaped sections).
  //  kChain: nearest-neighbour chaining from the separation point (any section; jumps between
  //    disconnected pieces come out longer than Ld and are switched off).
  enum class Ordering { kAngle, kChain };
  Ordering ordering = Ordering::kAngle;

  // Eq. 10 quadrature: false = midpoint rule (the paper), true = exact straight segment.
  bool exact_segment = false;
  // Filament nodes move with the interpolated SPH velocity; true adds the filaments' own
  // induced velocity at the nodes (rings then travel by themselves).
  bool self_induction = false;

  // How Eq. 9's induced velocity u' enters the liquid inside Cv.
  //  kReplace: v <- v - u'_previous + u'_now; the induced part never accumulates.
  //  kAccumulate: v <- v + u'_now every step, Eq. 9 read as an increment (grows without bound
  //    under a frozen filament; kept to show why kReplace is the default).
  enum class Superposition { kReplace, kAccumulate };
  Superposition superposition = Superposition::kReplace;

  // Where u' is evaluated: 0 = at every liquid particle in Cv (direct); > 0 = on a lattice of
  // this spacing (m) over the liquid in Cv, interpolated trilinearly
  // (synthesis/grid_interpolated_field.h).
  double evaluation_spacing = 0.0;
  // u' is evaluated every this many steps (and at every emission event); in between, each liquid
  // particle in Cv keeps the u' it was given (Lagrangian), particles entering Cv get none until
  // the next evaluation. Filaments move about 1 m/s, a few mm per step against a 0.25 m core, so
  // the field changes little between evaluations; the staleness is measured in tests/wake.
  int evaluation_interval = 1;
  // How the Biot-Savart sums of u' (filament segments or vortex blobs, and filament
  // self-induction) are evaluated: 0 = every element directly; theta in (0, 1) = Barnes-Hut tree,
  // clusters of elements seen under less than theta expanded to second order
  // (vortex/vortex_tree.h). The default 0.5 differs from the direct sum by 0.13 % (relative L2)
  // on the quick cylinder's wake (tests/wake/tree_summation_scene_test.cpp) and makes the sum
  // 3-4x cheaper on the paper bunny's (README).
  double opening_angle = 0.5;

  // Wake elements alive (filament nodes, or vortex particles) are at most element_budget x
  // (liquid particles in Cv); beyond that, elements are removed: whole filaments in
  // budget_removal's order, vortex particles oldest first (0: no bound; the paper removes only
  // on leaving Cv). Why a bound: a section loop is born around the obstacle and can leave only
  // past its downstream end, through liquid the body slows to 0.2-0.6 v0, stretching as it
  // goes; on the paper bunny the filament population grew linearly (482 filaments, 64,500
  // nodes after 10 s, 5.5x the liquid in Cv) and wake synthesis from 0.10 to 1.0 of the WCSPH
  // step (vortex particles alike: 10,700 after 9.3 s). The liquid in Cv carries u' at its
  // particles, so elements beyond its particle count add cost faster than resolved structure.
  // The default 0.75 holds wake synthesis near 0.2 of the WCSPH step over the bunny's 20 s
  // (1.0: 0.22-0.25, at the target; 0.5: 0.15 with half the induced speed near the body;
  // README, element budget trade).
  double element_budget = 0.75;
  // Which filaments go first when the budget is exceeded.
  //  kOldest: in emission order (the ones that have travelled farthest downstream).
  //  kLongest: most nodes first (the most stretched, mostly loops still around the body). The
  //    default: on the paper bunny at 10 s it keeps loops to 8 m behind the body (90th
  //    percentile of the nodes 5.4 m behind its back) where kOldest keeps them within 0.5 m.
  enum class BudgetRemoval { kOldest, kLongest };
  BudgetRemoval budget_removal = BudgetRemoval::kLongest;

  // Vortex particle variant only, shedding mode: its own emission clock, events per second. The
  // street's f = 2 St |v0| / D is the filaments' pattern, not the baseline's: the paper ran its
  // comparison with every method at its f = 5, emitting wherever Eq. 4 finds separation (both
  // sides at once). In the sections mode the baseline shares emission_frequency.
  double vortex_emission_frequency = 5.0;

  // Vortex particle variant only (Shao et al. 2013, reconstructed): half-life of |omega_p| under
  // the artificial dissipation term, s.
  double vortex_half_life = 1.0;

  // Vortex particle variant only. kBaseline: particles move with the SPH velocity and stretch by
  // its gradient, as Shao et al. 2013 is reconstructed. kFull, a full vortex
  // particle method (vortex/vortex_particle_method.h): each particle also moves with the
  // velocity all the others induce (mutual induction), stretches by the gradient of the total
  // field (SPH + the particles' own), and diffuses its vorticity by particle strength exchange
  // with vortex_viscosity over the core radius. The half-life decay and the |v0| cap apply to both.
  enum class VortexParticleMethod { kBaseline, kFull };
  VortexParticleMethod vortex_particle_method = VortexParticleMethod::kBaseline;
  // nu of kFull's strength exchange, m^2/s; the scene default is its nominal mu / rho0.
  double vortex_viscosity = 1e-3;

  // v0, the liquid's velocity relative to the obstacles, m/s (scene "flow_velocity" or the
  // channel speed). Plane alpha's normal and Cv's direction.
  Vec3 flow_velocity{1.0, 0.0, 0.0};
};

// What the wake stages did in the step just taken; written to the per-step table. Zero for
// variants without the stage.
struct WakeDiagnostics {
  std::uint64_t separation_points = 0;  // obstacle particles with Re_i > Re0 this step
  std::uint64_t elements_emitted = 0;   // filaments or vortex particles born this step
  std::uint64_t filaments_alive = 0;    // after this step's removals
  std::uint64_t filament_nodes = 0;     // nodes of the alive filaments
  std::uint64_t vortex_particles = 0;   // alive vortex particles
  std::uint64_t liquid_in_region = 0;   // liquid particles in Cv this step
  double total_circulation = 0.0;       // sum of Gamma over alive filaments, m^2/s
  double max_induced_speed = 0.0;       // max |u'| applied to the liquid this step, m/s
};

}  // namespace wake
