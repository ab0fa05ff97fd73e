// crater-fronts: the kinematic interface tests (single vortex, classic cosine vortex,
// Zalesak's disk, deformation field) in memory, one grid level per run. Prints one JSON
// object (the level of summary.json) on stdout; --snapshots DIR writes the markers at the
// case's picture times as CSV.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "core/levelset.hpp"
#include "solve/interfaces/front_metrics.hpp"
#include "solve/interfaces/front_tracker.hpp"
#include "solve/interfaces/shapes.hpp"

using namespace crater;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Case {
  VelocityFieldSpec field;
  double t_end = 0;
  double pictures[4] = {0, 0, 0, 0};  // picture times (the last is t_end)
  std::string shape;                  // "circle" at (cx, cy) or "zalesak"
  double cx = 0.5, cy = 0.75, r = 0.15;
};

Case make_case(const std::string& name, double period) {
  Case c;
  if (name == "vortex") {  // the paper's: full strength, reversed at t = 8
    c.field.type = "single_vortex";
    c.field.reverse_at = 8;
    c.t_end = 16;
    c.pictures[1] = 4;
    c.pictures[2] = 8;
  } else if (name == "vortex_cosine") {  // classic, field times cos(pi t / 8)
    c.field.type = "single_vortex_cosine";
    c.field.period = period > 0 ? period : 8;
    c.t_end = c.field.period;
  } else if (name == "deformation") {
    c.field.type = "deformation";
    c.field.period = period > 0 ? period : 2;
    c.t_end = c.field.period;
    c.cy = 0.5;
  } else if (name == "zalesak") {  // one full turn about the centre
    c.field.type = "rotation";
    c.field.omega = 1.0;
    c.t_end = 2 * kPi;
    c.shape = "zalesak";
  } else {
    throw InputError("crater-fronts: unknown case '" + name +
                     "' (vortex, vortex_cosine, zalesak, deformation)");
  }
  if (c.shape.empty()) c.shape = "circle";
  if (c.pictures[1] == 0) {
    c.pictures[1] = 0.25 * c.t_end;
    c.pictures[2] = 0.5 * c.t_end;
  }
  c.pictures[3] = c.t_end;
  return c;
}

Front initial_front(const Case& c, double spacing) {
  return c.shape == "zalesak" ? zalesak_front("body", spacing)
                              : circle_front("body", c.cx, c.cy, c.r, spacing);
}

void write_markers(const std::string& path, const Front& f) {
  std::ofstream o(path);
  if (!o) throw RunError("crater-fronts: cannot write " + path);
  o.precision(10);
  o << "x,y\n";
  for (std::size_t k = 0; k < f.size(); ++k) o << f.x[k] << ',' << f.y[k] << '\n';
  if (f.closed && f.size()) o << f.x[0] << ',' << f.y[0] << '\n';
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int usage() {
  std::cerr << "usage: crater-fronts --case vortex|vortex_cosine|zalesak|deformation --n N"
               " [--period T] [--cfl C] [--interpolation bilinear|cubic|exact]"
               " [--insertion midpoint|spline] [--merge M] [--insert I] [--spacing S]"
               " [--projection nearest_segment|nearest_marker] [--threads K]"
               " [--project-every-step] [--max-markers M] [--snapshots DIR]\n";
  return kExitBadInput;
}

int run(int argc, char** argv) {
  std::string name, snapdir;
  int n = 0;
  double period = 0, cfl = 0.5;
  bool every_step = false;
  std::size_t marker_cap = 2000000;
  FrontTrackingOptions o;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto val = [&]() -> std::string {
      if (a + 1 >= argc) throw InputError("crater-fronts: " + k + " needs a value");
      return argv[++a];
    };
    auto num = [&]() {
      const std::string v = val();
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end) throw InputError("crater-fronts: " + k + " '" + v + "' is not a number");
      return x;
    };
    if (k == "--case") name = val();
    else if (k == "--n") n = static_cast<int>(num());
    else if (k == "--period") period = num();
    else if (k == "--cfl") cfl = num();
    else if (k == "--interpolation") o.interpolation = val();
    else if (k == "--insertion") o.insertion = val();
    else if (k == "--merge") o.merge_below = num();
    else if (k == "--insert") o.insert_above = num();
    else if (k == "--spacing") o.spacing = num();
    else if (k == "--projection") o.projection = val();
    else if (k == "--threads") o.threads = static_cast<int>(num());
    else if (k == "--project-every-step") every_step = true;
    else if (k == "--max-markers") marker_cap = static_cast<std::size_t>(num());
    else if (k == "--snapshots") snapdir = val();
    else if (k == "-h" || k == "--help") return usage();
    else throw InputError("crater-fronts: unknown argument '" + k + "'");
  }
  if (name.empty() || n < 4) throw InputError("crater-fronts: --case and --n >= 4 are required");
  if (!(cfl > 0 && cfl <= 1)) throw InputError("crater-fronts: --cfl must be in (0, 1]");
  const Case c = make_case(name, period);

  const auto t_start = Clock::now();
  Grid g;
  g.cells = {n, n};
  auto field = make_velocity_field(c.field);
  FrontTracker ft(g, o);
  std::vector<Front> fronts{initial_front(c, ft.marker_spacing())};
  const Front exact = initial_front(c, 1e-5);  // the final shape equals the initial one
  const double L = front_length(exact);

  std::vector<double> phi0, phi;
  const auto t_run = Clock::now();
  ft.project(fronts[0], phi0);
  const double a_ls0 = levelset_area(phi0, g), a_poly0 = polygon_area(fronts[0]);
  const double dt_max = cfl / 0.5 * ft.stable_dt(*field, 0.0);
  long steps = 0;
  std::size_t max_markers = fronts[0].size();
  double max_length = front_length(fronts[0]), project_s = 0;
  if (!snapdir.empty()) write_markers(snapdir + "/markers_t0.csv", fronts[0]);
  for (int seg = 1; seg < 4; ++seg) {
    const double t0 = c.pictures[seg - 1], t1 = c.pictures[seg];
    // Whole steps per segment, strictly below the stable step, landing on t1 exactly.
    const long m = static_cast<long>(std::floor((t1 - t0) / dt_max)) + 1;
    const double dt = (t1 - t0) / m;
    for (long s = 0; s < m; ++s) {
      ft.advance(fronts, *field, t0 + s * dt, dt);
      max_markers = std::max(max_markers, fronts[0].size());
      if (fronts[0].size() > marker_cap)
        throw RunError("crater-fronts: " + std::to_string(fronts[0].size()) +
                       " markers at t = " + std::to_string(t0 + (s + 1) * dt) +
                       " exceed --max-markers (the front is not resolved: it grows loops)");
      if (every_step) {
        const auto p0 = Clock::now();
        ft.project(fronts[0], phi);
        project_s += seconds(p0, Clock::now());
      }
    }
    steps += m;
    max_length = std::max(max_length, front_length(fronts[0]));
    const auto p0 = Clock::now();
    ft.project(fronts[0], phi);  // the picture-time projection belongs to the run
    project_s += seconds(p0, Clock::now());
    if (!snapdir.empty()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "/markers_t%g.csv", t1);
      write_markers(snapdir + buf, fronts[0]);
    }
  }
  const double wall = seconds(t_run, Clock::now());

  // Metrics at t_end against the exact (initial) shape.
  const auto t_met = Clock::now();
  std::vector<double> phi_exact;
  signed_distance(exact, g, phi_exact, o.band_cells);
  const double a_ls = levelset_area(phi, g), a_poly = polygon_area(fronts[0]);
  const double a_exact = polygon_area(exact);
  const double sym = symmetric_difference_area(fronts[0], exact);
  const double sym_grid = grid_symmetric_difference(phi_exact, phi, g);
  const double metrics_s = seconds(t_met, Clock::now());

  Json lv = Json::object();
  lv["case"] = name;
  lv["cells"] = Json(std::vector<int>{n, n});
  lv["h"] = g.hmin();
  lv["steps"] = steps;
  lv["wall_s"] = wall;
  lv["markers_per_s"] = double(ft.evaluations()) / 3.0 / std::max(wall, 1e-12);
  Json& mt = lv["metrics"] = Json::object();
  mt["area_loss_pct"] = 100 * (a_ls0 - a_ls) / a_ls0;
  mt["area_loss_polygon_pct"] = 100 * (a_poly0 - a_poly) / a_poly0;
  mt["area_error_polygon_pct"] = 100 * (a_poly - a_exact) / a_exact;
  mt["l1_error"] = sym / L;
  mt["l1_error_grid"] = sym_grid / L;
  mt["max_markers"] = static_cast<long>(max_markers);
  mt["final_markers"] = static_cast<long>(fronts[0].size());
  mt["max_length"] = max_length;
  mt["exact_length"] = L;
  mt["projection_s"] = project_s;
  mt["metrics_s"] = metrics_s;
  mt["total_s"] = seconds(t_start, Clock::now());
  Json& op = lv["options"] = Json::object();
  op["interpolation"] = o.interpolation;
  op["insertion"] = o.insertion;
  op["merge_below"] = o.merge_below;
  op["insert_above"] = o.insert_above;
  op["spacing"] = o.spacing;
  op["projection"] = o.projection;
  op["cfl"] = cfl;
  op["threads"] = o.threads;
  op["project_every_step"] = every_step;
  if (c.field.period > 0) op["period"] = c.field.period;
  std::cout << lv.dump(0) << std::endl;
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return run_program("crater-fronts", [&]() -> int {
    return run(argc, argv);
  });
}
