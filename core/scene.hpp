#pragma once
// The scene: what crater-pre builds and crater-solve runs. Parsed from TOML (SI units, or
// quantities as strings with units). Every key is checked: unknown keys, wrong types,
// missing keys and non-physical values are InputErrors naming the file, key and reason.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/scene_overrides.hpp"

namespace crater {

struct BodySpec {
  std::string name;
  std::string shape;                     // box | disk | sphere | cylinder | polygon | gmsh
  std::string material;
  std::array<double, 2> center{0, 0};    // disk, sphere
  double radius = 0;                     // disk, sphere, cylinder
  double length = 0;                     // cylinder (along the axis, y = z)
  std::array<double, 2> lower{0, 0};     // box
  std::array<double, 2> upper{0, 0};
  double base = 0;                       // cylinder: axial position of its lower face
  std::vector<std::array<double, 2>> points;  // polygon (counter-clockwise or not)
  std::string file;                      // gmsh: .geo, .step, .brep (relative to the scene)
  double scale = 1.0;                    // gmsh import: coordinates times scale = metres
  std::array<double, 2> velocity{0, 0};
  double temperature = 293.0;
  // Multimaterial scenes with [cracks] enabled: whether the body's failed material grows
  // cracks (a projectile whose broken material should stay a body, for one).
  bool cracks = true;
  // Hydro scenes: the body's initial density and pressure (< 0: not given; the density
  // then defaults to the material's reference density).
  double density = -1;
  double pressure = -1;
};

// The state of the space no body occupies (hydro scenes), and of inflow boundaries.
struct FlowState {
  double density = -1;
  double pressure = -1;
  std::array<double, 2> velocity{0, 0};
  std::string material;
};

// CE/SE choices (CESE.md): derivative weighting and source integration.
struct SchemeSpec {
  std::string derivative = "a_alpha";  // a_alpha | c_tau
  double alpha = 1.0;
  double sigma0 = 1.0;
  bool implicit_source = false;
  bool geometric_sources = true;
  bool positivity_fallback = true;  // reduce SEs to constants where a state turns bad
  // r-z form: automatic (the physics decides: r-weighted for Euler, geometric sources for
  // the solid), geometric_sources (the paper's) or r_weighted (conservative in r-z).
  std::string axisymmetric_form = "automatic";
};

struct MaterialSpec {
  std::string name;
  std::string use;        // library entry it derives from ("" for none)
  double density = 0;     // kg/m^3 (0: not given; kinematic tracers need none)
  std::string text;       // the merged TOML of the material, stored for later models
};

struct KinematicsSpec {
  std::string field;                     // translation | rotation | single_vortex | ...
  std::array<double, 2> velocity{0, 0};
  std::array<double, 2> center{0.5, 0.5};
  double omega = 0;
  double period = 0;
  double reverse_at = -1;                // < 0: never
};

// Defaults: the best measured on the paper's vortex (runs/vortex/bounds.csv): spline
// insertion above 6 d; the paper's own first-try bounds were midpoint insertion above 3 d.
struct FrontSpec {
  std::string interpolation = "bilinear";
  double merge_below = 0.25;  // in units of the marker spacing d = h/4
  double insert_above = 6.0;
  std::string insertion = "spline";
  std::string projection = "nearest_segment";
  double spacing = 0.25;      // initial marker spacing d in units of h
};

struct OutputSpec {
  long long every_steps = 0;  // 0: not by steps
  double every_time = 0;      // 0: not by time
};

struct SolverSpec {
  // kinematic: a prescribed velocity moves the fronts; hydro: the CE/SE solver advances
  // one material's flow over the whole grid (bodies set its initial state); multimaterial:
  // one CE/SE solver per material, coupled by a ghost-fluid method at the tracked fronts
  // (solve/multimaterial), void where no body is.
  std::string mode = "kinematic";
  double cfl = 0.5;
  double dt_max = 0;               // 0: none
  long long max_steps = 0;         // 0: none
};

// Multimaterial scenes: the ghost-fluid interface treatment (solve/multimaterial).
struct InterfaceSpec {
  double friction = 0.0;     // Coulomb coefficient at contacts (0: frictionless slip)
  double band_cells = 4.0;   // ghost band width outside each material, in cells
  bool separation = true;    // a contact whose normal traction turns tensile separates
  // Free surfaces (void, separated contacts): "mirror" (image state, traction odd) or
  // "riemann" (the acoustic free-surface state of the probed material).
  std::string free_surface = "mirror";
  // How the materials act on each other at their fronts: "ghost_fluid" (the modified ghost
  // fluid, solve/multimaterial/ghost_fluid.cpp).
  std::string coupling = "ghost_fluid";
  // Velocity that moves a free surface's markers: "extrapolated" (the interior velocity by
  // a parabola through three probes along the normal) or "ghost" (the ghost's own).
  std::string free_surface_velocity = "extrapolated";
  // The interface's normal Riemann problem: "acoustic" (linearised, Z = rho c_L) or
  // "nonlinear" (elastic precursor, shock Hugoniot, release isentrope of each material).
  std::string riemann = "acoustic";
  // "none", "budget": each material's mass and energy defect of a step put back near its
  // front (solve/multimaterial/conservation_correction.hpp), or "budget_momentum": its
  // axial momentum defect as well.
  std::string correction = "none";
  // Which vertices the correction may change: "inside" (the region's own within two cells
  // of its front, none within two cells of an open side) or "all" (every vertex the budget
  // counts within two cells inside the front, ghosts and open sides included).
  std::string correction_band = "inside";
};

// [cracks]: crack growth by marker loops (solve/multimaterial/cracks.hpp; the paper's
// section 3.3): a vertex whose material has failed gets a closed loop of markers, a void
// cut out of its body; loops that come close are joined into one crack.
struct CrackSpec {
  bool enabled = false;
  // Radius of a new loop around a failed vertex, in cells: the failed vertex lies outside
  // its body, its neighbours (a cell away) inside; small, so that the loop takes little out
  // of the material (0.15: 0.07 of a cell's area) and opens with the motion of its faces; at
  // least 0.1, so that its 8 markers lie farther apart than the tracker's merge length
  // (h/16 by default).
  double nucleation_radius_cells = 0.15;
  // Loops closer than this (cells) are joined into one crack: 1.25 joins the loops of two
  // failed vertices next to each other (gap 0.7 h at the default radius) or diagonal
  // (1.11 h), never two with an intact vertex between them (1.7 h).
  double merge_distance_cells = 1.25;
  // A failed vertex alongside a crack, within this many cells of its faces, is shielded:
  // the crack has relieved it (damaged material of a face, not a new crack). Ahead of a
  // crack's end it is not: the crack grows there. Without it, spall-1d at 10 cells/mm
  // grew four parallel cracks through its 0.8 mm band of failed vertices.
  double shield_cells = 5.0;
  // What a new loop takes out of the material is handed to the vertices around it (true),
  // or left to the ghost fill and the front motion, which give it back as the crack
  // closes (false).
  bool hand_over = true;
};

// [diagnostics]: what a run writes beyond its checkpoints, for the developers' probes.
struct DiagnosticsSpec {
  // step_budgets.csv beside the checkpoints: per step and material the budget changes of
  // the coupling, the march and the front motion (multimaterial scenes).
  bool step_budgets = false;
};

struct Scene {
  std::string path;      // the file it came from
  std::string text;      // the scene text, embedded in every checkpoint
  std::string name;
  double end_time = 0;
  Grid grid;
  std::array<std::string, 4> boundary{"outflow", "outflow", "outflow", "outflow"};  // x-, x+, y-, y+
  std::vector<BodySpec> bodies;
  std::vector<MaterialSpec> materials;
  std::optional<KinematicsSpec> kinematics;
  FrontSpec fronts;
  std::optional<FlowState> ambient;
  std::optional<FlowState> inflow;
  SchemeSpec scheme;
  InterfaceSpec interfaces;
  CrackSpec cracks;
  DiagnosticsSpec diagnostics;
  OutputSpec output;
  SolverSpec solver;

  const MaterialSpec* material(const std::string& n) const;
};

// Parses a scene file; text is the file's content (path is used in messages and to find
// files the scene names). Overrides (crater-pre --set) apply to the text before any check;
// with overrides, Scene::text is the overridden scene (core/scene_overrides.hpp).
// Throws InputError.
Scene parse_scene_text(const std::string& text, const std::string& path,
                       const std::vector<SceneOverride>& overrides = {});
Scene parse_scene_file(const std::string& path, const std::vector<SceneOverride>& overrides = {});

// Where data/materials.toml lives: $CRATER_DATA_DIR, else the source tree's data/.
std::string data_dir();

// The scene's schema per mode ([solver] mode): the names of solve/modes.hpp's table (a unit
// test holds the two equal), whether bodies carry their own state (density, pressure),
// and the parser of the mode's sections.
class SceneTable;
struct SceneModeSchema {
  std::string name;
  bool body_state = false;
  void (*sections)(SceneTable& top, Scene& s);
};
const std::vector<SceneModeSchema>& scene_mode_schemas();
const std::vector<std::string>& scene_modes();

}  // namespace crater
