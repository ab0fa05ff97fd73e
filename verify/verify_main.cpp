// crater-verify: runs one named verification case of the CE/SE solver in memory at a given
// resolution and writes its level record (cells, h, steps, wall_s, cell_updates_per_s,
// metrics) as JSON and, for 1D cases, a profile CSV. The pipelines (pipelines/*.mk) call
// it once per level and assemble runs/<case>/summary.json.
//
//   crater-verify CASE --cells N [--cfl C] [--alpha A] [--ctau] [--json F] [--profile F]
//                      [--tend T] [--steps-max K]
// Cases: sod-x sod-r sod-r-src sod-diag smooth-wave pulse sedov-cyl sedov-sph noh leblanc
//        einfeldt-123 smooth-wave-diag rz-bump; --rz-form geometric|r-weighted|auto picks the
//        r-z form (cese::AxisymmetricForm; default: the Options default); --no-fallback disables the positivity fallback
//        (for stability scans, where it must not hide an instability).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "solve/cese/solver.hpp"
#include "solve/exact/noh.hpp"
#include "solve/exact/riemann.hpp"
#include "solve/exact/sedov.hpp"
#include "solve/physics/euler.hpp"

using namespace crater;
using cese::Boundary;
using cese::Boundaries;

namespace {

struct Args {
  std::string name;
  int cells = 100;
  double cfl = 0.8;
  double alpha = 1.0;
  bool ctau = false;
  bool no_fallback = false;
  bool side_taylor = false;
  std::string rz_form;  // r-z form: "" (the Options default), geometric, r-weighted, auto
  double rdep = -1;  // sedov: deposit radius (m); default 2.5 h
  double p0 = -1;    // noh: ambient pressure (default 1e-6)
  double length = -1;  // noh: domain side (default 1 m)
  double t0 = -1;    // sedov: start from the exact solution at t0 instead of a deposit
  double tend = -1;  // < 0: the case's own end time
  std::string json, profile;
};

struct Outcome {
  Json metrics = Json::object();
  std::vector<std::string> header;          // profile columns
  std::vector<std::vector<double>> rows;    // profile rows
  std::array<int, 2> cells{0, 0};
  double h = 0;
  long steps = 0;
  double wall = 0;
};

Boundaries all(Boundary b) {
  Boundaries s;
  for (auto& x : s) x.kind = b;
  return s;
}

cese::Options options(const Args& a) {
  cese::Options o;
  o.alpha = a.alpha;
  o.derivative = a.ctau ? cese::Derivative::c_tau : cese::Derivative::a_alpha;
  o.positivity_fallback = !a.no_fallback;
  o.side_taylor = a.side_taylor;
  if (a.rz_form == "geometric") o.axisymmetric_form = cese::AxisymmetricForm::geometric_sources;
  else if (a.rz_form == "r-weighted") o.axisymmetric_form = cese::AxisymmetricForm::r_weighted;
  else if (a.rz_form == "auto") o.axisymmetric_form = cese::AxisymmetricForm::automatic;
  else if (!a.rz_form.empty())
    throw InputError("crater-verify: --rz-form must be geometric, r-weighted or auto");
  return o;
}

// Runs the solver to t_end and times it.
void march(cese::Solver& s, double t_end, double cfl, Outcome& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out.steps = s.run_until(t_end, cfl);
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cells = s.grid().cells;
  out.h = s.grid().h(0);
  out.metrics["positivity_fallback_points"] = s.fallbacks();
  out.metrics["r_weighted"] = s.r_weighted();
  if (s.r_weighted()) out.metrics["unconserved_reductions"] = s.unconserved_reductions();
}

// ---- Riemann problems along one axis (Sod, LeBlanc, Einfeldt 1-2-3) ------------------

struct Tube {
  exact::Primitive1D left, right;
  double gamma, x0, t_end, length;
};

Tube sod_tube() { return {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 0.5, 0.2, 1.0}; }

// 1D tube on an n x 1 strip, periodic across. along_r: on an r-z grid from the axis, with
// the geometric sources off (what a radial code does before its 1/r terms).
// sources: keep the r-z terms on (sod-r-src: a cylindrical shock tube, not 1D-exact; the
// L1 "errors" against the planar solution are only a regression/sanity figure).
void riemann_1d(const Args& a, const Tube& tb, bool along_r, Outcome& out,
                bool sources = false) {
  Grid g;
  g.geometry = along_r ? Geometry::axisymmetric : Geometry::planar;
  g.cells = {a.cells, 1};
  g.lower = {0.0, 0.0};
  g.upper = {tb.length, tb.length / a.cells};
  Boundaries b = all(Boundary::outflow);
  b[2].kind = b[3].kind = Boundary::periodic;
  if (along_r) b[0].kind = Boundary::axis;
  cese::Options o = options(a);
  o.geometric_sources = sources;
  cese::Solver s(g, make_ideal_gas(tb.gamma), o, b);
  s.set_initial([&](double x, double, double* w) {
    const auto& st = x < tb.x0 ? tb.left : tb.right;
    w[0] = st.rho, w[1] = st.u, w[2] = 0.0, w[3] = st.p;
  });
  const double t_end = a.tend > 0 ? a.tend : tb.t_end;
  march(s, t_end, a.cfl, out);
  exact::RiemannSolution ex(tb.left, tb.right, tb.gamma);
  double l1[3] = {0, 0, 0}, rho_min = 1e300, p_min = 1e300;
  out.header = {along_r ? "r" : "x", "rho", "u", "p", "rho_exact", "u_exact", "p_exact"};
  for (int i = 0; i <= a.cells; ++i) {
    double w[4];
    s.primitive_at_node(i, 0, w);
    const double x = g.xn(i);
    const auto e = ex.sample((x - tb.x0) / t_end);
    const double wt = (i == 0 || i == a.cells) ? 0.5 * g.h(0) : g.h(0);
    l1[0] += wt * std::fabs(w[0] - e.rho);
    l1[1] += wt * std::fabs(w[1] - e.u);
    l1[2] += wt * std::fabs(w[3] - e.p);
    rho_min = std::min(rho_min, w[0]);
    p_min = std::min(p_min, w[3]);
    out.rows.push_back({x, w[0], w[1], w[3], e.rho, e.u, e.p});
  }
  out.metrics["density_l1_error"] = l1[0];
  out.metrics["velocity_l1_error"] = l1[1];
  out.metrics["pressure_l1_error"] = l1[2];
  out.metrics["density_min"] = rho_min;
  out.metrics["pressure_min"] = p_min;
  out.metrics["end_time_s"] = t_end;
}

// Sod along the diagonal of a doubly periodic [0, 2]^2 grid: the state depends on
// xi = (x + y) mod 2, high for xi in [0.4, 1.2): two tubes per period along
// s = (x + y)/sqrt 2, far enough apart that their waves do not meet by t = 0.2.
void sod_diag(const Args& a, Outcome& out) {
  const Tube tb = sod_tube();
  Grid g;
  g.cells = {a.cells, a.cells};
  g.lower = {0.0, 0.0};
  g.upper = {2.0, 2.0};
  cese::Solver s(g, make_ideal_gas(tb.gamma), options(a), all(Boundary::periodic));
  auto xi_of = [](double x, double y) { return std::fmod(x + y + 8.0, 2.0); };
  s.set_initial([&](double x, double y, double* w) {
    const double xi = xi_of(x, y);
    const auto& st = (xi >= 0.4 && xi < 1.2) ? tb.left : tb.right;
    w[0] = st.rho, w[1] = 0, w[2] = 0, w[3] = st.p;
  });
  const double t_end = a.tend > 0 ? a.tend : tb.t_end;
  march(s, t_end, a.cfl, out);
  const double r2 = std::sqrt(2.0);
  exact::RiemannSolution ex(tb.left, tb.right, tb.gamma);
  // Exact state: each point takes the solution of the nearer discontinuity. At xi = 1.2
  // the high state is on the left (Sod's tube); at xi = 0.4 (and 2.4) it is on the right:
  // the mirrored tube, state(s) = reflection of Sod at -s.
  auto exact_at = [&](double xi) {
    // Midpoints of the high region [0.4, 1.2) and of the low region [1.2, 2.4).
    if (xi >= 0.8 && xi < 1.8) return ex.sample((xi - 1.2) / r2 / t_end);
    const double s1 = ((xi >= 1.8 ? xi - 2.0 : xi) - 0.4) / r2;
    auto e = ex.sample(-s1 / t_end);
    e.u = -e.u;
    return e;
  };
  double l1 = 0, sym = 0, area = 0, umax_cross = 0;
  const double hx = g.h(0);
  for (int j = 0; j < a.cells; ++j)
    for (int i = 0; i < a.cells; ++i) {  // nodes 0..n-1: one period without duplicates
      double w[4];
      s.primitive_at_node(i, j, w);
      const auto e = exact_at(xi_of(g.xn(i), g.yn(j)));
      l1 += std::fabs(w[0] - e.rho) * hx * hx;
      area += hx * hx;
      // Velocity across the diagonal must stay zero (u = v for a diagonal tube).
      umax_cross = std::max(umax_cross, std::fabs(w[1] - w[2]) / std::sqrt(2.0));
      double w2[4];
      s.primitive_at_node(j, i, w2);  // mirror in x = y
      sym = std::max(sym, std::fabs(w[0] - w2[0]));
    }
  // Per tube of unit length: domain mean times the period along s, over two tubes.
  const double period = 2.0 / r2;
  out.metrics["density_l1_error"] = l1 / area * period / 2.0;
  out.metrics["cross_velocity_max"] = umax_cross;
  out.metrics["density_asymmetry_max"] = sym;
  out.metrics["end_time_s"] = t_end;
  out.header = {"x", "rho", "u", "p", "rho_exact", "u_exact", "p_exact"};
  for (int i = 0; i < a.cells; ++i) {  // along the diagonal i = j: xi = 2 x
    double w[4];
    s.primitive_at_node(i, i, w);
    const double xi = xi_of(g.xn(i), g.yn(i));
    const auto e = exact_at(xi);
    out.rows.push_back({xi / r2, w[0], (w[1] + w[2]) / r2, w[3], e.rho, e.u, e.p});
  }
}

// ---- smooth density wave (CESE.md section 4) -----------------------------------------

void smooth_wave(const Args& a, Outcome& out, double ux = 1.0, double vy = 0.5) {
  Grid g;
  g.cells = {a.cells, a.cells};
  g.lower = {0, 0};
  g.upper = {1, 1};
  cese::Solver s(g, make_ideal_gas(1.4), options(a), all(Boundary::periodic));
  const double pi = std::acos(-1.0);
  auto rho = [&](double x, double y) { return 1.0 + 0.2 * std::sin(2 * pi * (x + y)); };
  s.set_initial([&](double x, double y, double* w) {
    w[0] = rho(x, y), w[1] = ux, w[2] = vy, w[3] = 1.0;
  });
  const double t_end = a.tend > 0 ? a.tend : 1.0;
  march(s, t_end, a.cfl, out);
  double l1 = 0, linf = 0;
  const int n = a.cells;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double w[4];
      s.primitive_at_node(i, j, w);
      const double e = std::fabs(w[0] - rho(g.xn(i) - ux * t_end, g.yn(j) - vy * t_end));
      l1 += e;
      linf = std::max(linf, e);
    }
  out.metrics["density_l1_error"] = l1 / (double(n) * n);
  out.metrics["density_linf_error"] = linf;
  out.metrics["end_time_s"] = t_end;
}

// ---- acoustic pulse ------------------------------------------------------------------
// A right-running simple wave of small amplitude (rho' = eps f, u' = c rho'/rho0,
// p' = c^2 rho') along direction d of a periodic grid: the pressure-excess centroid must
// move by c t along +d, and nothing may run the other way.
void pulse(const Args& a, Outcome& out) {
  const double gamma = 1.4, rho0 = 1.0, p0 = 1.0, c = std::sqrt(gamma * p0 / rho0);
  const double eps = 1e-3, width = 0.05, L = 1.0;
  const double t_end = a.tend > 0 ? a.tend : 0.3;
  // Four runs: +x, -x, +y, -y on thin strips.
  const char* names[4] = {"plus_x", "minus_x", "plus_y", "minus_y"};
  double worst_speed = 0, worst_back = 0;
  long steps = 0;
  double wall = 0;
  for (int d = 0; d < 4; ++d) {
    const int axis = d / 2;
    const double sgn = (d % 2 == 0) ? 1.0 : -1.0;
    Grid g;
    g.cells = axis == 0 ? std::array<int, 2>{a.cells, 2} : std::array<int, 2>{2, a.cells};
    g.lower = {0, 0};
    g.upper = axis == 0 ? std::array<double, 2>{L, 2 * L / a.cells}
                        : std::array<double, 2>{2 * L / a.cells, L};
    cese::Solver s(g, make_ideal_gas(gamma), options(a), all(Boundary::periodic));
    const double x0 = sgn > 0 ? 0.3 : 0.7;
    auto f = [&](double q) { return std::exp(-0.5 * (q - x0) * (q - x0) / (width * width)); };
    s.set_initial([&](double x, double y, double* w) {
      const double q = axis == 0 ? x : y;
      const double dr = eps * f(q);
      w[0] = rho0 + dr;
      w[1] = axis == 0 ? sgn * c * dr / rho0 : 0.0;
      w[2] = axis == 1 ? sgn * c * dr / rho0 : 0.0;
      w[3] = p0 + c * c * dr;
    });
    Outcome o;
    march(s, t_end, a.cfl, o);
    steps += o.steps;
    wall += o.wall;
    // Centroid of p - p0 along the axis, and the excess behind (opposite side of x0).
    double m0 = 0, m1 = 0, back = 0, peak = 0;
    for (int k = 0; k < a.cells; ++k) {
      double w[4];
      s.primitive_at_node(axis == 0 ? k : 0, axis == 0 ? 0 : k, w);
      const double q = (axis == 0 ? g.xn(k) : g.yn(k));
      const double dp = w[3] - p0;
      peak = std::max(peak, std::fabs(dp));
      const bool behind = sgn > 0 ? q < x0 : q > x0;
      if (behind) back = std::max(back, std::fabs(dp));
      else {
        m0 += dp;
        m1 += dp * q;
      }
    }
    if (d == 0) {  // profile of the +x run against the linear-acoustics translate
      out.header = {"x", "rho", "u", "p", "rho_exact", "u_exact", "p_exact"};
      for (int k = 0; k <= a.cells; ++k) {
        double w[4];
        s.primitive_at_node(k, 0, w);
        const double q = g.xn(k), dr = eps * f(q - c * t_end);
        out.rows.push_back({q, w[0], w[1], w[3], rho0 + dr, c * dr / rho0, p0 + c * c * dr});
      }
    }
    const double moved = (m1 / m0 - x0) * sgn;
    const double speed = moved / t_end;
    Json r = Json::object();
    r["centroid_displacement_m"] = moved;
    r["speed_m_per_s"] = speed;
    r["speed_relative_error"] = (speed - c) / c;
    r["backward_amplitude_fraction"] = back / (c * c * eps);
    r["peak_amplitude_fraction"] = peak / (c * c * eps);
    out.metrics[names[d]] = r;
    worst_speed = std::max(worst_speed, std::fabs(speed - c) / c);
    worst_back = std::max(worst_back, back / (c * c * eps));
    out.cells = g.cells;
    out.h = g.h(axis);
  }
  out.metrics["sound_speed_m_per_s"] = c;
  out.metrics["speed_relative_error_max"] = worst_speed;
  out.metrics["backward_amplitude_fraction_max"] = worst_back;
  out.metrics["end_time_s"] = t_end;
  out.steps = steps;
  out.wall = wall;
  out.cells = {a.cells, 2};
}

}  // namespace

Tube leblanc_tube() {
  // LeBlanc: pressure ratio 1e9 (p from rho e: (gamma - 1) rho e = 2/3 * 0.1 and 2/3 * 1e-10).
  return {{1.0, 0.0, 2.0 / 3.0 * 1e-1}, {1e-3, 0.0, 2.0 / 3.0 * 1e-10}, 5.0 / 3.0, 3.0, 6.0,
          9.0};
}
Tube einfeldt_tube() {
  // Einfeldt 1-2-3: two rarefactions leaving a near-vacuum at the centre.
  return {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 1.4, 0.5, 0.15, 1.0};
}

// ---- radial blasts on a quarter plane: Sedov (cylindrical/spherical), Noh -------------

// Bilinear interpolation of the vertex primitives at (x, y) inside the domain.
void sample(const cese::Solver& s, double x, double y, double* w) {
  const Grid& g = s.grid();
  const double fx = (x - g.lower[0]) / g.h(0), fy = (y - g.lower[1]) / g.h(1);
  const int i = std::min(std::max(int(fx), 0), g.cells[0] - 1);
  const int j = std::min(std::max(int(fy), 0), g.cells[1] - 1);
  const double a = fx - i, b = fy - j;
  double c[4][4];
  s.primitive_at_node(i, j, c[0]);
  s.primitive_at_node(i + 1, j, c[1]);
  s.primitive_at_node(i, j + 1, c[2]);
  s.primitive_at_node(i + 1, j + 1, c[3]);
  for (int q = 0; q < 4; ++q)
    w[q] = (1 - a) * (1 - b) * c[0][q] + a * (1 - b) * c[1][q] + (1 - a) * b * c[2][q] +
           a * b * c[3][q];
}

// Shock radius along the ray at angle theta: the outermost crossing of the level
// rho_level, linearly interpolated between samples h/4 apart.
double shock_on_ray(const cese::Solver& s, double theta, double rmax, double level) {
  const double dr = s.grid().h(0) / 4;
  double prev_r = 0, prev = 0, found = 0;
  for (double r = 0; r <= rmax; r += dr) {
    double w[4];
    sample(s, r * std::cos(theta), r * std::sin(theta), w);
    if (r > 0 && prev >= level && w[0] < level)
      found = prev_r + dr * (prev - level) / (prev - w[0]);
    prev_r = r, prev = w[0];
  }
  return found;
}

// Node weights (area of the node's region inside the domain, unweighted by r).
double node_area(const Grid& g, int i, int j) {
  const double wx = (i == 0 || i == g.cells[0]) ? 0.5 : 1.0;
  const double wy = (j == 0 || j == g.cells[1]) ? 0.5 : 1.0;
  return wx * wy * g.h(0) * g.h(1);
}

// Mean |rho - exact| over the quarter disc r < rmax (area-weighted, in the x-y / r-z plane).
template <class Exact>
double density_l1(const cese::Solver& s, double rmax, const Exact& ex) {
  const Grid& g = s.grid();
  double e = 0, area = 0;
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      const double r = std::hypot(g.xn(i), g.yn(j));
      if (r >= rmax) continue;
      double w[4];
      s.primitive_at_node(i, j, w);
      const double A = node_area(g, i, j);
      e += A * std::fabs(w[0] - ex(r));
      area += A;
    }
  return e / area;
}

cese::Boundaries quarter_plane(bool rz) {
  Boundaries b = all(Boundary::outflow);
  b[0].kind = rz ? Boundary::axis : Boundary::mirror;
  b[2].kind = Boundary::mirror;
  return b;
}

void radial_profile(const cese::Solver& s, double t,
                    const std::function<exact::Primitive1D(double)>& ex, bool rz,
                    Outcome& out) {
  out.header = {rz ? "r" : "x", "rho", "u", "p", "rho_exact", "u_exact", "p_exact"};
  for (int i = 0; i <= s.grid().cells[0]; ++i) {
    double w[4];
    s.primitive_at_node(i, 0, w);
    const double r = s.grid().xn(i);
    const auto e = ex(r);
    out.rows.push_back({r, w[0], w[1], w[3], e.rho, e.u, e.p});
  }
  (void)t;
}

// Sedov: E = 1 (per unit length for j = 2), rho0 = 1, gamma 1.4, t = 1, on [0, 1.2]^2;
// j = 2 on the planar quarter plane, j = 3 on the r-z half space z >= 0. The energy goes
// into the vertices within 2.5 h of the origin as uniform pressure, scaled so that the
// discrete energy integral is exactly E (over the symmetric images).
void sedov(const Args& a, int j, Outcome& out) {
  const bool rz = j == 3;
  const double gamma = 1.4, rho0 = 1.0, p0 = 1e-5, E = 1.0, L = 1.2;
  const double t_end = a.tend > 0 ? a.tend : 1.0;
  Grid g;
  g.geometry = rz ? Geometry::axisymmetric : Geometry::planar;
  g.cells = {a.cells, a.cells};
  g.lower = {0, 0};
  g.upper = {L, L};
  cese::Solver s(g, make_ideal_gas(gamma), options(a), quarter_plane(rz));
  const double rdep = a.rdep > 0 ? a.rdep : 2.5 * g.h(0);
  auto init = [&](double P) {
    s.set_initial([&](double x, double y, double* w) {
      w[0] = rho0, w[1] = 0, w[2] = 0, w[3] = std::hypot(x, y) <= rdep ? P : p0;
    });
    for (int c = 0; c < 4; ++c) {  // piecewise constant start
      std::fill(s.vertices().Ux[c].begin(), s.vertices().Ux[c].end(), 0.0);
      std::fill(s.vertices().Uy[c].begin(), s.vertices().Uy[c].end(), 0.0);
    }
    return s.integral(3);
  };
  // integral(3) is per unit depth over the quarter (j = 2) or per radian over z >= 0.
  const double images = rz ? 4 * std::acos(-1.0) : 4.0;
  exact::SedovSolution ex(j, gamma, rho0, E);
  double P = 0, e_start = 0;
  if (a.t0 > 0) {
    // Start from the similarity solution at t0 (the shock already resolved by many
    // cells), floored where the exact density and pressure go to zero at the centre.
    s.set_initial([&](double x, double y, double* w) {
      const double r = std::hypot(x, y);
      const auto e = ex.sample(r, a.t0);
      w[0] = std::max(e.rho, 1e-2), w[1] = r > 0 ? e.u * x / r : 0.0;
      w[2] = r > 0 ? e.u * y / r : 0.0, w[3] = std::max(e.p, p0);
    });
    s.set_time(a.t0);
    e_start = s.integral(3);
    out.metrics["start_time_s"] = a.t0;
    out.metrics["start_shock_radius_m"] = ex.shock_radius(a.t0);
  } else {
    const double e0 = init(p0), e1 = init(1.0);
    P = p0 + (E / images) / ((e1 - e0) / (1.0 - p0));
    e_start = init(P);
    out.metrics["deposit_radius_m"] = rdep;
  }
  march(s, t_end, a.cfl, out);
  const double R = ex.shock_radius(t_end);
  double rho_max = 0;
  for (int jj = 0; jj <= g.cells[1]; ++jj)
    for (int i = 0; i <= g.cells[0]; ++i) {
      double w[4];
      s.primitive_at_node(i, jj, w);
      rho_max = std::max(rho_max, w[0]);
    }
  const double pi = std::acos(-1.0);
  const double level = rho0 + 0.5 * (rho_max - rho0);
  double rs[3], mean = 0, worst = 0;
  const char* ray[3] = {"shock_radius_axis_x_m", "shock_radius_diagonal_m",
                        "shock_radius_axis_y_m"};
  for (int k = 0; k < 3; ++k) {
    rs[k] = shock_on_ray(s, k * pi / 4, 0.99 * L, level);
    out.metrics[ray[k]] = rs[k];
    mean += rs[k] / 3;
    worst = std::max(worst, std::fabs(rs[k] / R - 1));
  }
  out.metrics["shock_radius_m"] = mean;
  out.metrics["shock_radius_exact_m"] = R;
  out.metrics["shock_radius_relative_error"] = mean / R - 1;
  out.metrics["shock_radius_relative_error_max_ray"] = worst;
  out.metrics["shock_radius_anisotropy"] =
      (std::max({rs[0], rs[1], rs[2]}) - std::min({rs[0], rs[1], rs[2]})) / R;
  out.metrics["density_peak"] = rho_max;
  out.metrics["density_peak_exact"] = ex.peak_density();
  out.metrics["density_peak_ratio"] = rho_max / ex.peak_density();
  out.metrics["density_l1_error"] =
      density_l1(s, 1.1 * R, [&](double r) { return ex.sample(r, t_end).rho; });
  out.metrics["energy_relative_change"] = s.integral(3) / e_start - 1;
  out.metrics["similarity_xi0"] = ex.xi0();
  out.metrics["deposit_pressure_Pa"] = P;
  out.metrics["end_time_s"] = t_end;
  radial_profile(s, t_end, [&](double r) { return ex.sample(r, t_end); }, rz, out);
}

// A smooth spherical pressure bump at the origin of an r-z box (axis, walls): the
// source form does not conserve the r-weighted energy exactly, but its drift must
// converge at second order for smooth flow (checks the axis and the 1/r terms).
void rz_bump(const Args& a, Outcome& out) {
  Grid g;
  g.geometry = Geometry::axisymmetric;
  g.cells = {a.cells, a.cells};
  g.upper = {1, 1};
  Boundaries b = all(Boundary::slip_wall);
  b[0].kind = Boundary::axis;
  cese::Solver s(g, make_ideal_gas(1.4), options(a), b);
  s.set_initial([](double x, double y, double* w) {
    const double r2 = x * x + y * y;
    w[0] = 1.0 + 0.5 * std::exp(-r2 / 0.02), w[1] = 0, w[2] = 0;
    w[3] = 1.0 + 2.0 * std::exp(-r2 / 0.02);
  });
  const double m0 = s.integral(0), e0 = s.integral(3);
  march(s, a.tend > 0 ? a.tend : 0.3, a.cfl, out);
  out.metrics["mass_relative_change"] = s.integral(0) / m0 - 1;
  out.metrics["energy_relative_change"] = s.integral(3) / e0 - 1;
}

// Noh (spherical, r-z): rho0 = 1, |u| = 1 towards the origin, p0 = 1e-6, gamma 5/3,
// t = 0.6 on [0, 1]^2. Boundary data from the outer outflow sides reach r = 0.4 by then,
// so the errors are measured in r < 0.4.
void noh(const Args& a, Outcome& out) {
  exact::NohSolution ex;
  const double p0 = a.p0 > 0 ? a.p0 : 1e-6, t_end = a.tend > 0 ? a.tend : 0.6;
  Grid g;
  g.geometry = Geometry::axisymmetric;
  g.cells = {a.cells, a.cells};
  g.lower = {0, 0};
  const double L = a.length > 0 ? a.length : 1.0;
  g.upper = {L, L};
  cese::Solver s(g, make_ideal_gas(ex.gamma), options(a), quarter_plane(true));
  s.set_initial([&](double x, double y, double* w) {
    const double r = std::hypot(x, y);
    w[0] = ex.rho0;
    w[1] = r > 0 ? -ex.u0 * x / r : 0.0;
    w[2] = r > 0 ? -ex.u0 * y / r : 0.0;
    w[3] = p0;
  });
  march(s, t_end, a.cfl, out);
  const double R = ex.shock_radius(t_end), pi = std::acos(-1.0);
  const double rho2 = ex.post_shock_density(), rho1 = ex.sample(R * 1.0000001, t_end).rho;
  double rs[3], mean = 0, worst = 0;
  const char* ray[3] = {"shock_radius_axis_r_m", "shock_radius_diagonal_m",
                        "shock_radius_axis_z_m"};
  for (int k = 0; k < 3; ++k) {
    rs[k] = shock_on_ray(s, k * pi / 4, 0.4, 0.5 * (rho1 + rho2));
    out.metrics[ray[k]] = rs[k];
    mean += rs[k] / 3;
    worst = std::max(worst, std::fabs(rs[k] / R - 1));
  }
  // Plateau: mean density at 0.3 R < r < 0.8 R (away from the wall-heating dip at the
  // centre and from the smeared shock).
  double plateau = 0, area = 0, rho_centre;
  {
    double w[4];
    s.primitive_at_node(0, 0, w);
    rho_centre = w[0];
  }
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      const double r = std::hypot(g.xn(i), g.yn(j));
      if (r <= 0.3 * R || r >= 0.8 * R) continue;
      double w[4];
      s.primitive_at_node(i, j, w);
      plateau += node_area(g, i, j) * w[0];
      area += node_area(g, i, j);
    }
  out.metrics["shock_radius_m"] = mean;
  out.metrics["shock_radius_exact_m"] = R;
  out.metrics["shock_radius_relative_error"] = mean / R - 1;
  out.metrics["shock_radius_relative_error_max_ray"] = worst;
  out.metrics["density_plateau"] = area > 0 ? plateau / area : 0.0;
  out.metrics["density_plateau_exact"] = rho2;
  out.metrics["density_plateau_relative_error"] = area > 0 ? plateau / area / rho2 - 1 : 0.0;
  out.metrics["density_at_origin"] = rho_centre;
  out.metrics["ambient_pressure_Pa"] = p0;
  out.metrics["density_l1_error"] =
      density_l1(s, 0.4, [&](double r) { return ex.sample(r, t_end).rho; });
  out.metrics["end_time_s"] = t_end;
  radial_profile(s, t_end, [&](double r) { return ex.sample(r, t_end); }, true, out);
}


namespace {

void usage() {
  std::fprintf(stderr,
               "usage: crater-verify CASE --cells N [--cfl C] [--alpha A] [--ctau] "
               "[--no-fallback] [--rz-form geometric|r-weighted|auto] [--tend T] [--json FILE] [--profile FILE]\n"
               "cases: sod-x sod-r sod-diag smooth-wave smooth-wave-diag pulse sedov-cyl sedov-sph noh "
               "leblanc einfeldt-123\n");
}

Args parse(int argc, char** argv) {
  if (argc < 2) throw InputError("crater-verify: no case given");
  Args a;
  a.name = argv[1];
  for (int k = 2; k < argc; ++k) {
    const std::string o = argv[k];
    auto val = [&]() -> std::string {
      if (k + 1 >= argc) throw InputError("crater-verify: option " + o + " needs a value");
      return argv[++k];
    };
    if (o == "--cells") a.cells = std::atoi(val().c_str());
    else if (o == "--cfl") a.cfl = std::atof(val().c_str());
    else if (o == "--alpha") a.alpha = std::atof(val().c_str());
    else if (o == "--ctau") a.ctau = true;
    else if (o == "--no-fallback") a.no_fallback = true;
    else if (o == "--side-taylor") a.side_taylor = true;
    else if (o == "--rz-form") a.rz_form = val();
    else if (o == "--rdep") a.rdep = std::atof(val().c_str());
    else if (o == "--t0") a.t0 = std::atof(val().c_str());
    else if (o == "--p0") a.p0 = std::atof(val().c_str());
    else if (o == "--length") a.length = std::atof(val().c_str());
    else if (o == "--tend") a.tend = std::atof(val().c_str());
    else if (o == "--json") a.json = val();
    else if (o == "--profile") a.profile = val();
    else throw InputError("crater-verify: unknown option " + o);
  }
  if (a.cells < 2) throw InputError("crater-verify: --cells must be at least 2");
  if (!(a.cfl > 0)) throw InputError("crater-verify: --cfl must be positive");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  return run_program("crater-verify", [&]() -> int {
    const Args a = parse(argc, argv);
    Outcome out;
    const std::map<std::string, std::function<void()>> cases = {
        {"sod-x", [&] { riemann_1d(a, sod_tube(), false, out); }},
        {"sod-r", [&] { riemann_1d(a, sod_tube(), true, out); }},
        {"sod-r-src", [&] { riemann_1d(a, sod_tube(), true, out, true); }},
        {"sod-diag", [&] { sod_diag(a, out); }},
        {"smooth-wave", [&] { smooth_wave(a, out); }},
        {"smooth-wave-diag", [&] { smooth_wave(a, out, 1.0, 1.0); }},
        {"pulse", [&] { pulse(a, out); }},
        {"sedov-cyl", [&] { sedov(a, 2, out); }},
        {"sedov-sph", [&] { sedov(a, 3, out); }},
        {"noh", [&] { noh(a, out); }},
        {"rz-bump", [&] { rz_bump(a, out); }},
        {"leblanc", [&] { riemann_1d(a, leblanc_tube(), false, out); }},
        {"einfeldt-123", [&] { riemann_1d(a, einfeldt_tube(), false, out); }},
    };
    auto it = cases.find(a.name);
    if (it == cases.end()) {
      usage();
      throw InputError("crater-verify: unknown case '" + a.name + "'");
    }
    it->second();
    Json level = level_cost(out.cells[0], out.cells[1], out.h, out.steps, out.wall);
    level["cfl"] = a.cfl;
    level["alpha"] = a.alpha;
    level["derivative"] = a.ctau ? "c_tau_w3" : "a_alpha";
    level["rz_form"] = a.rz_form.empty() ? std::string("default") : a.rz_form;
    level["positivity_fallback"] = !a.no_fallback;
    level["metrics"] = out.metrics;
    const std::string text = level.dump(2) + "\n";
    if (a.json.empty()) std::cout << text;
    else write_text_atomic(a.json, text);
    if (!a.profile.empty()) {
      std::string csv;
      for (std::size_t k = 0; k < out.header.size(); ++k)
        csv += (k ? "," : "") + out.header[k];
      csv += "\n";
      char buf[64];
      for (const auto& r : out.rows) {
        for (std::size_t k = 0; k < r.size(); ++k) {
          std::snprintf(buf, sizeof buf, "%s%.10g", k ? "," : "", r[k]);
          csv += buf;
        }
        csv += "\n";
      }
      write_text_atomic(a.profile, csv);
    }
    return kExitOk;
  });
}
