#include "solve/materials/piston_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "solve/cese/solver.hpp"
#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/registry.hpp"
#include "solve/materials/strength/perfectly_plastic.hpp"

namespace crater::materials {

exact::EpMaterial ep_material(const MaterialModels& m, const std::string& who) {
  auto phys = make_physics(m);
  const auto* solid = dynamic_cast<const Solid<MieGruneisen>*>(phys.get());
  const auto* pp = dynamic_cast<const PerfectlyPlastic*>(m.yield.get());
  if (!solid || !pp)
    throw InputError(who + ": the exact solution needs a Mie-Gruneisen, perfectly plastic material");
  const MieGruneisen eos = solid->eos();
  exact::EpMaterial em;
  em.rho0 = eos.rho0;
  em.G = m.constants.G;
  em.Y = pp->yield({});
  em.pressure = [eos](double r, double e) { return eos.eval(r, r * e).p; };
  em.rho_max = eos.s > 1.0 ? eos.rho0 * eos.s / (eos.s - 1.0) : 1e300;
  return em;
}
namespace {

using cese::Boundary;

ReturnDerivatives derivative_mode(const std::string& s) {
  if (s == "keep") return ReturnDerivatives::keep;
  if (s == "scale") return ReturnDerivatives::scale;
  if (s == "project") return ReturnDerivatives::project;
  throw InputError("piston: --derivatives must be keep, scale or project, not '" + s + "'");
}

// The profile along the propagation axis, lab frame.
struct Profile {
  std::vector<double> x, rho, u, p, sxx, sig, ep;
};

Profile sample(const cese::Solver& solver, PistonAxis axis, double up) {
  const Physics& ph = solver.physics();
  const int n = axis == PistonAxis::z ? solver.grid().cells[1] : solver.grid().cells[0];
  const int ie = [&] {
    const auto names = ph.primitive_names();
    for (int c = 0; c < int(names.size()); ++c)
      if (names[c] == "eps_p") return c;
    return -1;
  }();
  Profile P;
  std::vector<double> w(ph.primitive_names().size());
  for (int k = 0; k <= n; ++k) {
    const bool z = axis == PistonAxis::z;
    solver.primitive_at_node(z ? 0 : k, z ? k : 0, w.data());
    P.x.push_back(z ? solver.grid().yn(k) : solver.grid().xn(k));
    P.rho.push_back(w[0]);
    P.u.push_back((z ? w[2] : w[1]) + up);
    P.p.push_back(w[3]);
    const double s = z ? w[5] : w[4];
    P.sxx.push_back(s);
    P.sig.push_back(-w[3] + s);
    P.ep.push_back(ie >= 0 ? w[ie] : 0.0);
  }
  return P;
}

// Position where q falls through level scanning from the far end towards the wall
// (linear interpolation between nodes); -1 if it never does.
double crossing(const std::vector<double>& x, const std::vector<double>& q, double level) {
  const bool up = q.front() > level;  // behind the waves is on the wall side
  for (int k = int(q.size()) - 1; k > 0; --k) {
    const bool here = up ? q[k - 1] > level : q[k - 1] < level;
    const bool next = up ? q[k] > level : q[k] < level;
    if (here && !next) {
      const double f = (level - q[k - 1]) / (q[k] - q[k - 1]);
      return x[k - 1] + f * (x[k] - x[k - 1]);
    }
  }
  return -1.0;
}

double mean_in(const std::vector<double>& x, const std::vector<double>& q, double a, double b,
               double& dev_max, double exact) {
  double s = 0;
  int n = 0;
  dev_max = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] >= a && x[k] <= b) {
      s += q[k], ++n;
      dev_max = std::max(dev_max, std::fabs(q[k] - exact));
    }
  return n ? s / n : std::nan("");
}

// Largest excursion beyond `behind` on [xf - W, xf] and beyond `ahead` on [xf, xf + W],
// as fractions of the jump.
void excursions(const std::vector<double>& x, const std::vector<double>& q, double xf, double W,
                double behind, double ahead, double& over, double& under) {
  const double jump = behind - ahead, sg = jump > 0 ? 1.0 : -1.0;
  over = under = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] >= xf - W && x[k] <= xf) over = std::max(over, sg * (q[k] - behind));
    if (x[k] >= xf && x[k] <= xf + W) under = std::max(under, sg * (ahead - q[k]));
  }
  over /= std::fabs(jump);
  under /= std::fabs(jump);
}

}  // namespace

PistonResult run_piston(const PistonSetup& s) {
  PhysicsRequest req;
  req.derivatives = derivative_mode(s.derivatives);
  req.plastic_strain = true;  // reported in the profile
  const MaterialModels models =
      parse_material_models(s.material, library_material_text(s.material), req);
  auto phys = make_physics(models);
  const exact::EpMaterial em = ep_material(models, "piston: material '" + s.material + "'");
  const auto* solid = dynamic_cast<const Solid<MieGruneisen>*>(phys.get());  // checked by ep_material
  const exact::EpPiston ex(em, s.speed);
  const double up = s.speed;
  const double L = s.length, n = s.cells;
  const double t_end = s.front_fraction * L / (ex.precursor_speed() - up);

  Grid g;
  cese::Boundaries b;
  cese::Options o;
  o.alpha = s.alpha;
  o.derivative = s.ctau ? cese::Derivative::c_tau : cese::Derivative::a_alpha;
  if (s.axis == PistonAxis::z) {
    g.geometry = Geometry::axisymmetric;
    g.cells = {2, s.cells};
    g.lower = {0, 0};
    g.upper = {2 * L / n, L};
    b[0].kind = Boundary::axis;
    b[1].kind = Boundary::slip_wall;
    b[2].kind = Boundary::mirror;
    b[3].kind = Boundary::outflow;
  } else {
    g.geometry = s.axis == PistonAxis::r ? Geometry::axisymmetric : Geometry::planar;
    g.cells = {s.cells, 1};
    g.lower = {0, 0};
    g.upper = {L, L / n};
    b[0].kind = s.axis == PistonAxis::r ? Boundary::axis : Boundary::mirror;
    b[1].kind = Boundary::outflow;
    b[2].kind = b[3].kind = Boundary::periodic;
    o.geometric_sources = false;  // along r: the planar equations on an r-z grid
  }
  cese::Solver solver(g, phys, o, b);
  const int nw = int(phys->primitive_names().size());
  const Layout& lay = solid->layout();
  solver.set_initial([&](double, double, double* w) {
    for (int c = 0; c < nw; ++c) w[c] = 0.0;
    w[0] = em.rho0;
    w[s.axis == PistonAxis::z ? 2 : 1] = -up;
    w[3] = em.pressure(em.rho0, 0.0);
    if (lay.T >= 0) w[lay.T] = 293.0;
  });

  PistonResult out;
  const auto t0 = std::chrono::steady_clock::now();
  out.steps = solver.run_until(0.5 * t_end, s.cfl);
  const Profile half = sample(solver, s.axis, up);
  out.steps += solver.run_until(t_end, s.cfl);
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Profile P = sample(solver, s.axis, up);
  out.cells = g.cells;
  out.h = L / n;
  const double h = out.h;

  const exact::EpState &s0 = ex.ahead(), &s1 = ex.middle(), &s2 = ex.behind();
  const bool two = ex.waves() == 2;
  // Exact front positions in the run's (wall) frame.
  const double X1 = (ex.precursor_speed() - up) * t_end, X2 = (ex.plastic_speed() - up) * t_end;
  // Every metric goes to the JSON record and, as a number, to out.values (for tests).
  auto put = [&](const std::string& k, double v) {
    out.metrics[k] = v;
    out.values[k] = v;
  };
  put("end_time_s", t_end);
  put("piston_speed_m_per_s", up);
  put("waves", double(ex.waves()));
  out.metrics["plastic"] = ex.plastic();
  put("positivity_fallbacks", double(solver.fallbacks()));
  bool finite = true;
  for (std::size_t k = 0; k < P.x.size(); ++k)
    finite = finite && std::isfinite(P.rho[k]) && std::isfinite(P.u[k]) &&
             std::isfinite(P.p[k]) && std::isfinite(P.sxx[k]);
  out.metrics["finite"] = finite;
  out.values["finite"] = finite ? 1.0 : 0.0;

  // Plateaus: middle half of each exact plateau.
  struct Q {
    const char* name;
    const std::vector<double>& v;
    double e1, e2, a;
  };
  const Q qs[] = {{"rho", P.rho, s1.rho, s2.rho, s0.rho},
                  {"u", P.u, s1.u, s2.u, s0.u},
                  {"p", P.p, s1.p, s2.p, s0.p},
                  {"sigma_xx", P.sig, s1.sigma_xx(), s2.sigma_xx(), s0.sigma_xx()}};
  double worst = 0;
  for (const auto& q : qs) {
    double dev;
    // Behind the last wave (next to the wall), relative to the whole jump from rest.
    const double a2 = 0.25 * X2, b2 = 0.75 * X2;
    const double m2 = mean_in(P.x, q.v, a2, b2, dev, q.e2);
    const double e2 = 100 * std::fabs(m2 - q.e2) / std::fabs(q.e2 - q.a);
    put(std::string("behind_") + q.name, m2);
    put(std::string("behind_") + q.name + "_error_pct", e2);
    put(std::string("behind_") + q.name + "_deviation_max_pct", 100 * dev / std::fabs(q.e2 - q.a));
    worst = std::max(worst, e2);
    if (two) {
      const double a1 = X2 + 0.25 * (X1 - X2), b1 = X2 + 0.75 * (X1 - X2);
      const double m1 = mean_in(P.x, q.v, a1, b1, dev, q.e1);
      const double e1 = 100 * std::fabs(m1 - q.e1) / std::fabs(q.e1 - q.a);
      put(std::string("precursor_") + q.name, m1);
      put(std::string("precursor_") + q.name + "_error_pct", e1);
      put(std::string("precursor_") + q.name + "_deviation_max_pct",
          100 * dev / std::fabs(q.e1 - q.a));
      worst = std::max(worst, e1);
    }
  }
  put("plateau_error_max_pct", worst);
  if (two) put("hel_sigma_xx", out.values["precursor_sigma_xx"]);

  // Fronts by the mid-level crossings of the velocity; speeds from t/2 to t.
  const double W = two ? std::min(10 * h, 0.5 * (X1 - X2)) : 10 * h;
  auto front = [&](const char* tag, double lo, double hi, double Xe, double De,
                   const exact::EpState& behind, const exact::EpState& ahead) {
    const double level = 0.5 * (lo + hi);
    const double xf = crossing(P.x, P.u, level), xh = crossing(half.x, half.u, level);
    const std::string t(tag);
    put(t + "_front_m", xf + up * t_end);  // lab frame: from the piston's initial face
    put(t + "_front_exact_m", Xe + up * t_end);
    put(t + "_front_error_cells", (xf - Xe) / h);
    const double speed = (xf - xh) / (0.5 * t_end) + up;
    put(t + "_speed_m_per_s", speed);
    put(t + "_speed_exact_m_per_s", De);
    put(t + "_speed_error_pct", 100 * (speed - De) / De);
    double ov, un;
    excursions(P.x, P.u, xf, W, behind.u, ahead.u, ov, un);
    put(t + "_u_overshoot_pct", 100 * ov);
    put(t + "_u_undershoot_pct", 100 * un);
    excursions(P.x, P.sig, xf, W, behind.sigma_xx(), ahead.sigma_xx(), ov, un);
    put(t + "_sigma_xx_overshoot_pct", 100 * ov);
    put(t + "_sigma_xx_undershoot_pct", 100 * un);
    // Width: distance between the 10 % and 90 % levels, in cells.
    const double x10 = crossing(P.x, P.u, lo + 0.1 * (hi - lo));
    const double x90 = crossing(P.x, P.u, lo + 0.9 * (hi - lo));
    put(t + "_width_10_90_cells", (x10 - x90) / h);
  };
  if (two) {
    front("elastic", s0.u, s1.u, X1, ex.precursor_speed(), s1, s0);
    front("plastic", s1.u, s2.u, X2, ex.plastic_speed(), s2, s1);
  } else {
    front(ex.plastic() ? "plastic" : "elastic", s0.u, s2.u, X1, ex.precursor_speed(), s2, s0);
  }

  Json& R = out.reference;
  R["solution"] = "exact two-wave jump conditions (solve/exact/ep_piston.cpp), lab frame";
  R["material"] = s.material;
  R["rho0"] = em.rho0;
  R["shear_modulus"] = em.G;
  R["yield_stress"] = em.Y;
  R["yield_density"] = ex.yield_density();
  R["waves"] = ex.waves();
  R["precursor_speed_m_per_s"] = ex.precursor_speed();
  R["plastic_speed_m_per_s"] = ex.plastic_speed();
  R["ahead"] = exact::to_json(s0);
  R["middle"] = exact::to_json(s1);
  R["behind"] = exact::to_json(s2);

  const char* cx = s.axis == PistonAxis::x ? "x" : s.axis == PistonAxis::r ? "r" : "z";
  out.header = {cx, "rho", "u", "p", "sxx", "sigma_xx", "eps_p", "rho_exact", "u_exact",
                "p_exact", "sxx_exact", "sigma_xx_exact"};
  for (std::size_t k = 0; k < P.x.size(); ++k) {
    // Reported in the lab frame: the coordinate from the piston's initial face.
    const double xl = P.x[k] + up * t_end;
    const exact::EpState e = ex.sample(xl / t_end);
    out.rows.push_back({xl, P.rho[k], P.u[k], P.p[k], P.sxx[k], P.sig[k], P.ep[k], e.rho, e.u,
                        e.p, e.sxx, e.sigma_xx()});
  }
  return out;
}

}  // namespace crater::materials
