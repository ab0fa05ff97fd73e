// Solver set-up, initial state, time step, restart arrays and diagnostics.
#include "solve/cese/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "solve/cese/weighting.hpp"

namespace crater::cese {

void Level::resize(int ncomp, std::size_t npoints) {
  U.assign(ncomp, std::vector<double>(npoints, 0.0));
  Ux.assign(ncomp, std::vector<double>(npoints, 0.0));
  Uy.assign(ncomp, std::vector<double>(npoints, 0.0));
}

Solver::Solver(const Grid& grid, std::shared_ptr<const Physics> physics,
               const Options& options, const Boundaries& boundaries,
               std::unique_ptr<HaloExchange> halo)
    : grid_(grid), physics_(std::move(physics)), options_(options), bc_(boundaries),
      halo_(std::move(halo)) {
  if (!physics_) throw InputError("cese: no physics given");
  nc_ = physics_->components();
  if (nc_ < 1 || nc_ > kMaxComponents)
    throw InputError("cese: physics '" + physics_->name() + "' has " + std::to_string(nc_) +
                     " components (1.." + std::to_string(kMaxComponents) + " supported)");
  if (grid_.cells[0] < 1 || grid_.cells[1] < 1 || grid_.ghost < 1)
    throw InputError("cese: grid needs at least one cell per axis and one ghost layer");
  for (int axis = 0; axis < 2; ++axis) {
    const bool plo = bc_[2 * axis].kind == Boundary::periodic;
    const bool phi = bc_[2 * axis + 1].kind == Boundary::periodic;
    if (plo != phi)
      throw InputError(std::string("cese: periodic boundary on one side of axis ") +
                       (axis == 0 ? "x" : "y") + " only");
  }
  if (bc_[1].kind == Boundary::axis || bc_[2].kind == Boundary::axis ||
      bc_[3].kind == Boundary::axis)
    throw InputError("cese: the symmetry axis can only be the lower x (r) side");
  if (bc_[0].kind == Boundary::axis && grid_.on_domain_side(0) &&
      (!grid_.axisymmetric() || grid_.lower[0] != 0.0))
    throw InputError("cese: an axis boundary needs an axisymmetric grid starting at r = 0");
  if (grid_.axisymmetric() && grid_.lower[0] < 0.0)
    throw InputError("cese: axisymmetric grid must have r >= 0");
  if (grid_.axisymmetric() && options_.geometric_sources) {
    switch (options_.axisymmetric_form) {
      case AxisymmetricForm::geometric_sources: r_weighted_ = false; break;
      case AxisymmetricForm::r_weighted:
        if (options_.implicit_source)
          throw InputError("cese: the r-weighted r-z form needs explicit sources "
                           "(implicit_source is on)");
        r_weighted_ = true;
        break;
      case AxisymmetricForm::automatic:
        r_weighted_ = physics_->prefers_r_weighted() && !options_.implicit_source;
        break;
    }
  }
  if (!halo_) halo_ = std::make_unique<SerialHalo>(grid_, physics_, bc_);
  V_.resize(nc_, grid_.node_count());
  C_.resize(nc_, grid_.cell_count());
}

void Solver::set_initial(const InitialState& f) {
  const int nw = int(physics_->primitive_names().size());
  const double hx = grid_.h(0), hy = grid_.h(1), alpha = options_.alpha;
  const int n0 = grid_.cells[0], n1 = grid_.cells[1];
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= n1; ++j) {
    std::vector<double> w(nw);
    double U0[kMaxComponents], Um[kMaxComponents], Up[kMaxComponents];
    auto eval = [&](double x, double y, double* U) {
      f(x, y, w.data());
      physics_->to_conserved(w.data(), U);
    };
    for (int i = 0; i <= n0; ++i) {
      const double x = grid_.xn(i), y = grid_.yn(j);
      const std::size_t p = grid_.node(i, j);
      eval(x, y, U0);
      for (int c = 0; c < nc_; ++c) V_.U[c][p] = U0[c];
      for (int axis = 0; axis < 2; ++axis) {
        const double h = axis == 0 ? hx : hy;
        eval(x - (axis == 0 ? 0.5 * h : 0.0), y - (axis == 1 ? 0.5 * h : 0.0), Um);
        eval(x + (axis == 0 ? 0.5 * h : 0.0), y + (axis == 1 ? 0.5 * h : 0.0), Up);
        auto& D = axis == 0 ? V_.Ux : V_.Uy;
        for (int c = 0; c < nc_; ++c) {
          const double dm = (U0[c] - Um[c]) / (0.5 * h), dp = (Up[c] - U0[c]) / (0.5 * h);
          D[c][p] = w_alpha(dm, dp, alpha);
        }
      }
    }
  }
  time_ = 0.0;
  cycle_ = 0;
}

double Solver::stable_dt(double cfl) const {
  const int n0 = grid_.cells[0], n1 = grid_.cells[1];
  double smax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : smax)
  for (int j = 0; j <= n1; ++j) {
    const double* U[kMaxComponents];
    const double* Z[kMaxComponents];
    for (int c = 0; c < nc_; ++c) U[c] = Z[c] = &V_.U[c][grid_.node(0, j)];
    std::vector<double> s(n0 + 1), x(n0 + 1, 0.0);
    PointRow row{n0 + 1, U, Z, Z, x.data(), 0.0};
    physics_->signal_speeds(row, nullptr, nullptr, s.data());
    for (double v : s) smax = std::max(smax, v);
  }
  if (!(smax > 0.0) || !std::isfinite(smax))
    throw RunError("cese: no finite positive signal speed for the time step at cycle " +
                   std::to_string(cycle_));
  return cfl * grid_.hmin() / smax;
}

double Solver::max_speed_marched(bool& outside) const {
  const int n0 = grid_.cells[0], n1 = grid_.cells[1];
  const bool rows = !active_rows_.empty(), cols = !active_columns_.empty() && bc_[0].kind != Boundary::periodic;
  double smax = 0.0;
  int out = 0;
#pragma omp parallel for schedule(static) reduction(max : smax) reduction(| : out)
  for (int j = 0; j <= n1; ++j) {
    int a = 0, b = n0;
    if (rows && (j >= int(active_rows_.size()) || !active_rows_[std::size_t(j)])) a = 1, b = 0;
    if (cols && a <= b) {
      const auto& w = active_columns_[std::size_t(j)];
      a = std::max(w[0], 0), b = std::min(w[1], n0);
    }
    if (a > 0 || b < n0) out = 1;
    if (a > b) continue;
    const int n = b - a + 1;
    const double* U[kMaxComponents];
    const double* Z[kMaxComponents];
    for (int c = 0; c < nc_; ++c) U[c] = Z[c] = &V_.U[c][grid_.node(a, j)];
    std::vector<double> s(static_cast<std::size_t>(n)), x(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) x[std::size_t(i)] = grid_.xn(a + i);
    PointRow row{n, U, Z, Z, x.data(), grid_.yn(j)};
    physics_->signal_speeds(row, nullptr, nullptr, s.data());
    for (double v : s) smax = std::max(smax, v);
  }
  outside = out != 0;
  return smax;
}

double Solver::fastest_vertex(const std::vector<double>* phi, double below, int& fi, int& fj) const {
  const int n0 = grid_.cells[0], n1 = grid_.cells[1];
  std::vector<double> sp(std::size_t(n0 + 1)), x(sp.size());
  for (int i = 0; i <= n0; ++i) x[std::size_t(i)] = grid_.xn(i);
  double best = -1.0;
  fi = fj = -1;
  for (int j = 0; j <= n1; ++j) {
    const double* U[kMaxComponents];
    for (int c = 0; c < nc_; ++c) U[c] = &V_.U[c][grid_.node(0, j)];
    physics_->signal_speeds(PointRow{n0 + 1, U, U, U, x.data(), grid_.yn(j)}, nullptr, nullptr, sp.data());
    for (int i = 0; i <= n0; ++i) {
      if (phi && !((*phi)[grid_.node(i, j)] < below)) continue;
      if (sp[std::size_t(i)] > best) best = sp[std::size_t(i)], fi = i, fj = j;
    }
  }
  return best;
}

std::string Solver::vertex_text(int i, int j) const {
  const std::size_t p = grid_.node(i, j);
  const double rho = V_.U[0][p];
  char b[200];
  std::snprintf(b, sizeof b, "vertex (i=%d, j=%d) x=%g m y=%g m (rho = %.4g, velocity (%.4g, %.4g) m/s)", i, j,
                grid_.xn(i), grid_.yn(j), rho, V_.U[1][p] / rho, V_.U[2][p] / rho);
  return b;
}

void Solver::advance(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw RunError("cese: time step " + std::to_string(dt) + " is not positive at cycle " +
                   std::to_string(cycle_));
  half_ = 1;
  half_step(V_, C_, true, dt);
  halo_->exchange(C_);
  half_ = 2;
  half_step(C_, V_, false, dt);
  time_ += dt;
  ++cycle_;
}

long Solver::run_until(double t_end, double cfl, long max_steps) {
  long steps = 0;
  while (time_ < t_end * (1.0 - 1e-14)) {
    if (max_steps >= 0 && steps >= max_steps) break;
    double dt = stable_dt(cfl);
    if (time_ + dt > t_end) dt = t_end - time_;
    advance(dt);
    ++steps;
  }
  return steps;
}

std::vector<NamedArray> Solver::arrays() {
  std::vector<NamedArray> out;
  const auto names = physics_->component_names();
  for (int c = 0; c < nc_; ++c) {
    out.push_back({"node/" + names[c], &V_.U[c], Location::node});
    out.push_back({"node/" + names[c] + "_x", &V_.Ux[c], Location::node});
    out.push_back({"node/" + names[c] + "_y", &V_.Uy[c], Location::node});
  }
  return out;
}

void Solver::primitive_at_node(int i, int j, double* w) const {
  double U[kMaxComponents];
  const std::size_t p = grid_.node(i, j);
  for (int c = 0; c < nc_; ++c) U[c] = V_.U[c][p];
  physics_->to_primitive(U, w);
}

double Solver::integral(int c) const {
  // Moments of the SE region [x_v - h/2, x_v + h/2] clipped to the domain, weighted by r.
  auto moments = [&](int axis, int i, double& m0, double& m1) {
    const double h = grid_.h(axis);
    const double xv = grid_.lower[axis] + i * h;
    const double a = std::max(xv - 0.5 * h, grid_.lower[axis]);
    const double b = std::min(xv + 0.5 * h, grid_.upper[axis]);
    if (axis == 0 && grid_.axisymmetric()) {
      // int r dr and int r (r - xv) dr over [a, b].
      m0 = 0.5 * (b * b - a * a);
      m1 = (b * b * b - a * a * a) / 3.0 - xv * m0;
    } else {
      m0 = b - a;
      m1 = 0.5 * ((b - xv) * (b - xv) - (a - xv) * (a - xv));
    }
  };
  double total = 0.0;
  for (int j = 0; j <= grid_.cells[1]; ++j) {
    double my0, my1;
    moments(1, j, my0, my1);
    for (int i = 0; i <= grid_.cells[0]; ++i) {
      double mx0, mx1;
      moments(0, i, mx0, mx1);
      const std::size_t p = grid_.node(i, j);
      total += mx0 * my0 * V_.U[c][p] + mx1 * my0 * V_.Ux[c][p] + mx0 * my1 * V_.Uy[c][p];
    }
  }
  return total;
}

void Solver::throw_bad_state(bool cells, int i, int j, const Level& L) const {
  double U[kMaxComponents];
  const std::size_t p = cells ? grid_.cell(i, j) : grid_.node(i, j);
  for (int c = 0; c < nc_; ++c) U[c] = L.U[c][p];
  const double x = cells ? grid_.xc(i) : grid_.xn(i);
  const double y = cells ? grid_.yc(j) : grid_.yn(j);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "non-physical state at %s (i=%d, j=%d) x=%.6g m y=%.6g m: %s at step %ld "
                "(half step %d, t=%.9g s, physics %s)",
                cells ? "cell centre" : "vertex", i, j, x, y,
                physics_->violation(U).c_str(), cycle_ + 1, half_, time_,
                physics_->name().c_str());
  throw RunError(buf);
}

}  // namespace crater::cese
