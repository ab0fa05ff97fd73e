#include "core/scene.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/scene_table.hpp"
#include "core/suggest.hpp"

namespace crater {

namespace {

constexpr long long kMaxCellsPerAxis = 1 << 16;

toml::table parse_toml(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(path + ":" + std::to_string(src.begin.line) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
}

Geometry parse_geometry(SceneTable& t) {
  return t.choice("geometry", {"planar", "axisymmetric"}) == "planar" ? Geometry::planar
                                                                      : Geometry::axisymmetric;
}

void parse_grid(SceneTable t, Scene& s) {
  Grid& g = s.grid;
  g.lower = t.pair_or("lower", dim::length, {0.0, 0.0});
  g.upper = t.pair("upper", dim::length);
  for (int a = 0; a < 2; ++a)
    if (!(g.upper[a] > g.lower[a]))
      t.fail("upper", "upper[" + std::to_string(a) + "] must exceed lower[" + std::to_string(a) + "]");
  if (t.has("cells") && t.has("cell_size")) t.fail("cell_size", "give either cells or cell_size, not both");
  if (t.has("cell_size")) {
    double h = t.positive("cell_size", dim::length);
    for (int a = 0; a < 2; ++a) {
      double n = (g.upper[a] - g.lower[a]) / h;
      if (std::fabs(n - std::round(n)) > 1e-6 * n)
        t.fail("cell_size", "extent along axis " + std::to_string(a) + " is not a whole number of cells");
      g.cells[a] = int(std::llround(n));
    }
  } else {
    auto c = t.integer_pair("cells");
    for (int a = 0; a < 2; ++a) {
      if (c[a] <= 0) t.fail("cells", "cell counts must be positive, got " + std::to_string(c[a]));
      if (c[a] > kMaxCellsPerAxis) t.fail("cells", "more than " + std::to_string(kMaxCellsPerAxis) + " cells per axis");
      g.cells[a] = int(c[a]);
    }
  }
  for (int a = 0; a < 2; ++a)
    if (g.cells[a] <= 0 || g.cells[a] > kMaxCellsPerAxis)
      t.fail("cell_size", "gives " + std::to_string(g.cells[a]) + " cells along axis " + std::to_string(a));
  long long ghost = t.integer_or("ghost", 2);
  if (ghost < 1 || ghost > 8) t.fail("ghost", "ghost width must be 1..8, got " + std::to_string(ghost));
  g.ghost = int(ghost);
  double hx = g.h(0), hy = g.h(1);
  if (std::fabs(hx - hy) > 1e-9 * std::max(hx, hy))
    t.fail("cells", "cells must be square (h_x = " + std::to_string(hx) + ", h_y = " + std::to_string(hy) + ")");
  if (g.axisymmetric() && g.lower[0] < 0) t.fail("lower", "an axisymmetric grid cannot reach r < 0");
  t.finish();
}

void parse_boundary(SceneTable t, Scene& s) {
  static const std::vector<std::string> kinds = {"axis", "wall", "clamped", "outflow", "inflow", "periodic"};
  static const char* keys[4] = {"x_low", "x_high", "y_low", "y_high"};
  bool on_axis = s.grid.axisymmetric() && s.grid.lower[0] == 0.0;
  for (int k = 0; k < 4; ++k) {
    std::string fallback = (k == 0 && on_axis) ? "axis" : "outflow";
    s.boundary[k] = t.choice_or(keys[k], kinds, fallback);
    if (s.boundary[k] == "axis" && !(k == 0 && on_axis))
      t.fail(keys[k], "'axis' is only valid at x_low of an axisymmetric grid starting at r = 0");
  }
  if (on_axis && s.boundary[0] != "axis") t.fail("x_low", "an axisymmetric grid starting at r = 0 needs x_low = \"axis\"");
  for (int a = 0; a < 2; ++a)
    if ((s.boundary[2 * a] == "periodic") != (s.boundary[2 * a + 1] == "periodic"))
      t.fail(keys[2 * a], "periodic boundaries come in pairs");
  t.finish();
}

void check_inside_grid(SceneTable& t, const Scene& s, const std::string& key,
                       double xlo, double ylo, double xhi, double yhi) {
  const Grid& g = s.grid;
  const double tol = 1e-9 * std::max(g.upper[0] - g.lower[0], g.upper[1] - g.lower[1]);
  if (xlo < g.lower[0] - tol || ylo < g.lower[1] - tol || xhi > g.upper[0] + tol || yhi > g.upper[1] + tol) {
    std::ostringstream m;
    m << "body extends outside the grid: body spans [" << xlo << ", " << xhi << "] x [" << ylo << ", "
      << yhi << "] m, grid is [" << g.lower[0] << ", " << g.upper[0] << "] x [" << g.lower[1] << ", "
      << g.upper[1] << "] m";
    t.fail(key, m.str());
  }
}

const SceneModeSchema& mode_schema(const std::string& name) {
  for (const auto& m : scene_mode_schemas())
    if (m.name == name) return m;
  throw InputError("solver.mode: unknown mode '" + name + "'");  // the parser admits only the table's names
}

BodySpec parse_body(SceneTable t, const Scene& s, std::size_t index) {
  BodySpec b;
  b.name = t.string_or("name", "body" + std::to_string(index));
  b.shape = t.choice("shape", {"box", "disk", "sphere", "cylinder", "polygon", "gmsh"});
  b.material = t.string("material");
  b.velocity = t.pair_or("velocity", dim::velocity, {0.0, 0.0});
  b.temperature = t.positive_or("temperature", dim::temperature, 293.0);
  if (s.solver.mode == "multimaterial") b.cracks = t.boolean_or("cracks", true);
  if (mode_schema(s.solver.mode).body_state) {
    b.density = t.positive_or("density", dim::density, -1.0);
    b.pressure = t.quantity_or("pressure", dim::pressure, -1.0);
    if (t.has("pressure") && b.pressure < 0) t.fail("pressure", "must be >= 0");
  }
  const bool rz = s.grid.axisymmetric();
  if (b.shape == "box") {
    b.lower = t.pair("lower", dim::length);
    b.upper = t.pair("upper", dim::length);
    for (int a = 0; a < 2; ++a)
      if (!(b.upper[a] > b.lower[a])) t.fail("upper", "box upper must exceed lower along every axis (zero or negative size)");
    check_inside_grid(t, s, "upper", b.lower[0], b.lower[1], b.upper[0], b.upper[1]);
  } else if (b.shape == "disk" || b.shape == "sphere") {
    b.center = t.pair("center", dim::length);
    b.radius = t.positive("radius", dim::length);
    if (b.shape == "sphere" && !rz) t.fail("shape", "a sphere needs an axisymmetric scene (use a disk in planar geometry)");
    if (b.shape == "sphere" && b.center[0] != 0.0) t.fail("center", "a sphere must be centred on the axis (center[0] = 0)");
    if (b.shape == "disk" && rz && b.center[0] - b.radius < 0.0)
      t.fail("radius", "an off-axis disk in r-z (a torus) cannot cross the axis; use a sphere on the axis");
    double xlo = b.shape == "sphere" ? 0.0 : b.center[0] - b.radius;
    check_inside_grid(t, s, "radius", xlo, b.center[1] - b.radius, b.center[0] + b.radius, b.center[1] + b.radius);
  } else if (b.shape == "cylinder") {
    if (!rz) t.fail("shape", "a cylinder needs an axisymmetric scene (use a box in planar geometry)");
    b.radius = t.positive("radius", dim::length);
    b.length = t.positive("length", dim::length);
    b.base = t.quantity("base", dim::length);
    b.lower = {0.0, b.base};
    b.upper = {b.radius, b.base + b.length};
    check_inside_grid(t, s, "length", 0.0, b.base, b.radius, b.base + b.length);
  } else if (b.shape == "polygon") {
    b.points = t.points("points", dim::length);
    if (b.points.size() < 3) t.fail("points", "a polygon needs at least 3 points, got " + std::to_string(b.points.size()));
    double area2 = 0, xlo = 1e300, ylo = 1e300, xhi = -1e300, yhi = -1e300;
    for (std::size_t k = 0; k < b.points.size(); ++k) {
      const auto& p = b.points[k];
      const auto& q = b.points[(k + 1) % b.points.size()];
      area2 += p[0] * q[1] - q[0] * p[1];
      xlo = std::min(xlo, p[0]); xhi = std::max(xhi, p[0]);
      ylo = std::min(ylo, p[1]); yhi = std::max(yhi, p[1]);
    }
    // Zero area up to round-off: collinear or repeated points.
    if (std::fabs(area2) <= 1e-10 * ((xhi - xlo) * (xhi - xlo) + (yhi - ylo) * (yhi - ylo)))
      t.fail("points", "polygon has zero area (collinear or repeated points)");
    if (rz && xlo < 0) t.fail("points", "polygon reaches r < 0");
    check_inside_grid(t, s, "points", xlo, ylo, xhi, yhi);
  } else {  // gmsh
    b.file = t.string("file");
    b.scale = t.positive_or("scale", dim::none, 1.0);
    namespace fs = std::filesystem;
    fs::path p(b.file);
    if (p.is_relative()) p = fs::path(s.path).parent_path() / p;
    std::string ext = p.extension().string();
    if (ext != ".geo" && ext != ".step" && ext != ".stp" && ext != ".brep")
      t.fail("file", "unsupported geometry file '" + b.file + "' (expected .geo, .step, .stp or .brep)");
    if (!fs::exists(p)) t.fail("file", "geometry file '" + p.string() + "' does not exist");
    b.file = p.string();
  }
  t.finish();
  return b;
}

// The material library (data/materials.toml), parsed once.
const toml::table& material_library() {
  static toml::table lib = [] {
    std::string path = data_dir() + "/materials.toml";
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot read the material library");
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_toml(ss.str(), path);
  }();
  return lib;
}

Dimension property_dimension(const std::string& k) {
  if (k == "density") return dim::density;
  if (k == "specific_heat") return dim::specific_heat;
  if (k == "melt_temperature") return dim::temperature;
  if (k == "poisson_ratio") return dim::none;
  return dim::pressure;  // moduli
}

MaterialSpec parse_material(const std::string& name, SceneTable t) {
  MaterialSpec m;
  m.name = name;
  toml::table merged;
  m.use = t.string_or("use", "");
  if (!m.use.empty()) {
    const toml::table& lib = material_library();
    const toml::node* entry = lib.get(m.use);
    if (!entry || !entry->is_table()) {
      std::vector<std::string> names;
      for (const auto& [k, v] : lib) names.emplace_back(k.str());
      t.fail("use", "unknown library material '" + m.use + "'" + did_you_mean(m.use, names) +
                        " (see data/materials.toml)");
    }
    merged = *entry->as_table();
  }
  // Properties every model may read; the model sub-tables are checked by their models.
  static const std::vector<std::string> props = {"description", "density", "specific_heat",
                                                 "melt_temperature", "shear_modulus",
                                                 "poisson_ratio", "youngs_modulus"};
  static const std::vector<std::string> models = {"eos", "strength", "damage"};
  t.string_or("description", "");
  for (const auto& k : props) {
    if (k != "description" && t.has(k)) t.positive(k, property_dimension(k));
    t.allow(k);  // known even when absent, so a misspelling gets a suggestion
  }
  for (const auto& k : models) t.allow(k);
  t.finish();
  // Scene values override library values key by key (model sub-tables one level deep).
  if (const toml::table* own = t.raw()) {
    for (const auto& [k, v] : *own) {
      if (k.str() == "use") continue;
      toml::table* into = merged.get_as<toml::table>(k.str());
      if (into && v.is_table()) {
        for (const auto& [kk, vv] : *v.as_table()) into->insert_or_assign(kk.str(), vv);
      } else {
        merged.insert_or_assign(k.str(), v);
      }
    }
  }
  if (const toml::node* d = merged.get("density")) {
    if (d->is_number()) m.density = d->value<double>().value_or(0.0);
    else if (d->is_string()) m.density = parse_quantity(d->as_string()->get(), dim::density);
  }
  std::ostringstream os;
  os << merged;
  m.text = os.str();
  return m;
}

// [scheme]: the CE/SE choices of hydro and multimaterial scenes.
SchemeSpec parse_scheme(SceneTable t) {
  SchemeSpec c;
  c.derivative = t.choice_or("derivative", {"a_alpha", "c_tau"}, "a_alpha");
  c.alpha = t.quantity_or("alpha", dim::none, 1.0);
  if (c.alpha < 0 || c.alpha > 4) t.fail("alpha", "must lie in [0, 4]");
  c.sigma0 = t.positive_or("sigma0", dim::none, 1.0);
  c.implicit_source = t.boolean_or("implicit_source", false);
  c.geometric_sources = t.boolean_or("geometric_sources", true);
  c.positivity_fallback = t.boolean_or("positivity_fallback", true);
  c.axisymmetric_form = t.choice_or("axisymmetric_form", {"automatic", "geometric_sources", "r_weighted"}, "automatic");
  if (c.axisymmetric_form == "r_weighted" && c.implicit_source)
    t.fail("axisymmetric_form", "the r-weighted form has no point-implicit source; use implicit_source = false");
  t.finish();
  return c;
}

// The sections each mode adds to the scene (the schema half of solve/modes.hpp's table:
// its rows are these names).
// [kinematics]: the prescribed velocity field of a kinematic scene.
void parse_kinematic_sections(SceneTable& top, Scene& s) {
  top.require_table("kinematics", "a kinematic scene needs a [kinematics] section");
  SceneTable t = top.table("kinematics");
  KinematicsSpec k;
  k.field = t.choice("field", {"translation", "rotation", "single_vortex", "single_vortex_cosine", "deformation"});
  if (k.field == "translation") k.velocity = t.pair("velocity", dim::velocity);
  if (k.field == "rotation") {
    k.center = t.pair("center", dim::length);
    k.omega = t.quantity("omega", dim::rate);
  }
  if (k.field == "deformation" || k.field == "single_vortex_cosine") k.period = t.positive("period", dim::time);
  k.reverse_at = t.positive_or("reverse_at", dim::time, -1.0);
  t.finish();
  s.kinematics = k;
}

// [ambient], [inflow] and [scheme]: hydro scenes.
void parse_hydro_sections(SceneTable& top, Scene& s) {
  auto flow = [&](const char* key) -> std::optional<FlowState> {
    if (!top.has(key)) return std::nullopt;
    SceneTable t = top.table(key);
    FlowState f;
    f.material = t.string("material");
    if (!s.material(f.material)) t.fail("material", "unknown material '" + f.material + "'");
    f.density = t.positive("density", dim::density);
    f.pressure = t.quantity("pressure", dim::pressure);
    if (f.pressure < 0) t.fail("pressure", "must be >= 0");
    f.velocity = t.pair_or("velocity", dim::velocity, {0.0, 0.0});
    t.finish();
    return f;
  };
  s.ambient = flow("ambient");
  s.inflow = flow("inflow");
  for (int k = 0; k < 4; ++k)
    if (s.boundary[k] == "inflow" && !s.inflow) top.fail("inflow", "an inflow boundary needs an [inflow] state");
  s.scheme = parse_scheme(top.table("scheme"));
}

// [scheme], [interfaces], [cracks] and [diagnostics]: multimaterial scenes (void where no body is: no
// ambient).
void parse_multimaterial_sections(SceneTable& top, Scene& s) {
  s.scheme = parse_scheme(top.table("scheme"));
  SceneTable f = top.table("interfaces");
  s.interfaces.friction = f.quantity_or("friction", dim::none, 0.0);
  if (s.interfaces.friction < 0) f.fail("friction", "must be >= 0");
  s.interfaces.band_cells = f.positive_or("band_cells", dim::none, 4.0);
  if (s.interfaces.band_cells < 2.5 || s.interfaces.band_cells > 8)
    f.fail("band_cells", "must lie in [2.5, 8] cells (a full CE/SE step reads 2 cells across the interface)");
  s.interfaces.separation = f.boolean_or("separation", true);
  s.interfaces.free_surface = f.choice_or("free_surface", {"mirror", "riemann"}, "mirror");
  s.interfaces.coupling = f.choice_or("coupling", {"ghost_fluid"}, "ghost_fluid");
  s.interfaces.riemann = f.choice_or("riemann", {"acoustic", "nonlinear"}, "acoustic");
  s.interfaces.correction = f.choice_or("correction", {"none", "budget", "budget_momentum"}, "none");
  s.interfaces.correction_band = f.choice_or("correction_band", {"inside", "all"}, "inside");
  s.interfaces.free_surface_velocity =
      f.choice_or("free_surface_velocity", {"extrapolated", "ghost"}, "extrapolated");
  f.finish();
  SceneTable c = top.table("cracks");
  s.cracks.enabled = c.boolean_or("enabled", false);
  s.cracks.nucleation_radius_cells = c.positive_or("nucleation_radius_cells", dim::none, 0.15);
  if (s.cracks.nucleation_radius_cells < 0.1 || s.cracks.nucleation_radius_cells >= 0.5)
    c.fail("nucleation_radius_cells", "must lie in [0.1, 0.5) cells (the failed vertex outside its loop's body, its neighbours inside, "
           "8 markers farther apart than the tracker merges)");
  s.cracks.merge_distance_cells = c.positive_or("merge_distance_cells", dim::none, 1.25);
  if (s.cracks.merge_distance_cells >= 2.0 - 2.0 * s.cracks.nucleation_radius_cells)
    c.fail("merge_distance_cells", "must be below 2 - 2 nucleation_radius_cells (loops two cells apart have an intact vertex "
           "between them)");
  s.cracks.shield_cells = c.quantity_or("shield_cells", dim::none, 5.0);
  if (s.cracks.shield_cells < 0 || s.cracks.shield_cells > 10) c.fail("shield_cells", "must lie in [0, 10] cells");
  s.cracks.hand_over = c.boolean_or("hand_over", true);
  c.finish();
  SceneTable d = top.table("diagnostics");
  s.diagnostics.step_budgets = d.boolean_or("step_budgets", false);
  d.finish();
  for (int k = 0; k < 4; ++k)
    if (s.boundary[k] == "inflow") top.fail("boundary", "inflow boundaries are not supported in multimaterial scenes");
}

}  // namespace

const MaterialSpec* Scene::material(const std::string& n) const {
  for (const auto& m : materials)
    if (m.name == n) return &m;
  return nullptr;
}

std::string data_dir() {
  if (const char* d = std::getenv("CRATER_DATA_DIR")) return d;
  return std::string(CRATER_SOURCE_DIR) + "/data";
}

Scene parse_scene_text(const std::string& text, const std::string& path,
                       const std::vector<SceneOverride>& overrides) {
  toml::table root = parse_toml(text, path);
  apply_overrides(root, overrides);
  Scene s;
  s.path = path;
  s.text = overrides.empty() ? text : overridden_scene_text(root, path, overrides);
  SceneTable top(&root, path, "");

  // 1. [scene]: name, geometry, end time.
  {
    top.require_table("scene");
    SceneTable t = top.table("scene");
    s.name = t.string("name");
    s.grid.geometry = parse_geometry(t);
    s.end_time = t.positive("end_time", dim::time);
    t.finish();
  }
  // 2. [grid]
  top.require_table("grid");
  parse_grid(top.table("grid"), s);
  // 3. [solver] (the mode decides which keys bodies may have)
  {
    SceneTable t = top.table("solver");
    s.solver.mode = t.choice_or("mode", scene_modes(), "kinematic");
    s.solver.cfl = t.positive_or("cfl", dim::none, 0.5);
    if (s.solver.cfl > 1.0) t.fail("cfl", "CFL number above 1 is unstable for every scheme here");
    s.solver.dt_max = t.positive_or("dt_max", dim::time, 0.0);
    s.solver.max_steps = t.integer_or("max_steps", 0);
    if (s.solver.max_steps < 0) t.fail("max_steps", "must be >= 0");
    t.finish();
  }
  // 4. [boundary]
  parse_boundary(top.table("boundary"), s);
  // 5. [materials.NAME]
  {
    SceneTable mats = top.table("materials");
    for (const auto& key : mats.keys()) {
      if (!mats.has_table(key)) mats.fail(key, "expected a table [materials." + key + "]");
      SceneTable mt = mats.table(key);
      MaterialSpec m = parse_material(key, mt);
      s.materials.push_back(m);
    }
    mats.finish();
  }
  // 6. [[body]]
  {
    auto bodies = top.tables("body");
    if (bodies.empty()) top.fail("body", "the scene has no [[body]]");
    std::vector<std::string> material_names;
    for (const auto& m : s.materials) material_names.push_back(m.name);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      BodySpec b = parse_body(bodies[k], s, k);
      if (!s.material(b.material))
        bodies[k].fail("material", "unknown material '" + b.material + "'" +
                                       did_you_mean(b.material, material_names) +
                                       "; define it under [materials." + b.material + "]");
      for (const auto& other : s.bodies)
        if (other.name == b.name) bodies[k].fail("name", "duplicate body name '" + b.name + "'");
      s.bodies.push_back(b);
    }
  }
  // 8. [fronts]: marker tracking options.
  {
    SceneTable t = top.table("fronts");
    FrontSpec& f = s.fronts;
    f.spacing = t.positive_or("spacing", dim::none, 0.25);
    f.interpolation = t.choice_or("interpolation", {"bilinear", "cubic", "exact"}, "bilinear");
    f.merge_below = t.positive_or("merge_below", dim::none, 0.25);
    f.insert_above = t.positive_or("insert_above", dim::none, 6.0);
    if (f.insert_above <= 2.0 * f.merge_below)
      t.fail("insert_above", "must exceed twice merge_below, or reseeding oscillates");
    f.insertion = t.choice_or("insertion", {"midpoint", "spline"}, "spline");
    f.projection = t.choice_or("projection", {"nearest_segment", "nearest_marker"}, "nearest_segment");
    t.finish();
  }
  // 9. The sections of the scene's mode (scene_mode_schemas).
  for (const auto& m : scene_mode_schemas())
    if (m.name == s.solver.mode) m.sections(top, s);
  // 10. [output]
  {
    SceneTable t = top.table("output");
    s.output.every_steps = t.integer_or("every_steps", 0);
    if (s.output.every_steps < 0) t.fail("every_steps", "must be >= 0");
    s.output.every_time = t.positive_or("every", dim::time, 0.0);
    t.finish();
  }
  top.finish();
  return s;
}

const std::vector<SceneModeSchema>& scene_mode_schemas() {
  static const std::vector<SceneModeSchema> table = {
      {"kinematic", false, parse_kinematic_sections},
      {"hydro", true, parse_hydro_sections},
      {"multimaterial", false, parse_multimaterial_sections},
  };
  return table;
}

const std::vector<std::string>& scene_modes() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& m : scene_mode_schemas()) n.push_back(m.name);
    return n;
  }();
  return names;
}

Scene parse_scene_file(const std::string& path, const std::vector<SceneOverride>& overrides) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot read the scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_scene_text(ss.str(), path, overrides);
}

}  // namespace crater
