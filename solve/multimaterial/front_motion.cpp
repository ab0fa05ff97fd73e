#include "solve/multimaterial/front_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

namespace {

// Loops over the vertices that do only a few operations each run in threads only on
// grids this large: on smaller ones waking the threads costs more than the loop.
constexpr std::ptrdiff_t kThreadedVertices = std::ptrdiff_t(1) << 17;

FrontTrackingOptions tracking(const Scene& s) {
  FrontTrackingOptions o;
  o.interpolation = s.fronts.interpolation == "exact" ? "bilinear" : s.fronts.interpolation;
  o.merge_below = s.fronts.merge_below;
  o.insert_above = s.fronts.insert_above;
  o.insertion = s.fronts.insertion;
  o.projection = s.fronts.projection;
  o.spacing = s.fronts.spacing;
  o.band_cells = s.interfaces.band_cells + 3.0;
  return o;
}

}  // namespace

FrontMotion::FrontMotion(const Scene& scene, const Grid& grid, const SideRules& sides)
    : grid_(grid), sides_(sides), band_cells_(scene.interfaces.band_cells),
      extrapolate_(scene.interfaces.free_surface_velocity == "extrapolated"),
      tracker_(std::make_unique<FrontTracker>(grid, tracking(scene))) {
  for (const auto& b : scene.bodies) body_names_.push_back(b.name);
}

void FrontMotion::start(const std::vector<Material>& mats) {
  u0_.resize(mats.size());  // (kept from step to step: no fresh pages each step)
  v0_.resize(mats.size());
  for (std::size_t q = 0; q < mats.size(); ++q) node_velocity(mats[q], u0_[q], v0_[q]);
}

void FrontMotion::advance(std::vector<Front>& fronts, const std::vector<Material>& mats, double t, double dt) {
  for (std::size_t q = 0; q < mats.size(); ++q) {
    std::vector<double> u1, v1;
    node_velocity(mats[q], u1, v1);
    const std::ptrdiff_t n = std::ptrdiff_t(u1.size());
#pragma omp parallel for schedule(static) if (n >= kThreadedVertices)
    for (std::ptrdiff_t p = 0; p < n; ++p)
      u1[std::size_t(p)] = 0.5 * (u0_[q][std::size_t(p)] + u1[std::size_t(p)]),
      v1[std::size_t(p)] = 0.5 * (v0_[q][std::size_t(p)] + v1[std::size_t(p)]);
    std::vector<Front> mine;
    std::vector<std::size_t> where;
    for (std::size_t f = 0; f < fronts.size(); ++f)
      for (int b : mats[q].bodies)
        if (fronts[f].body == body_names_[std::size_t(b)]) {
          if (fronts[f].crack) {
            advance_crack(fronts[f], mats[q], dt);
            continue;
          }
          mine.push_back(std::move(fronts[f]));
          where.push_back(f);
        }
    tracker_->advance(mine, u1, v1, dt);
    for (std::size_t k = 0; k < mine.size(); ++k) fronts[where[k]] = std::move(mine[k]);
  }
  keep_in_grid(fronts, t + dt);
}

// Each marker with the velocity of the material one cell along the loop's outward normal
// (the mean of its two links' normals; a crack's inside is the void, so outward points
// into the material), probed at the end of the step (the state the march just made),
// through a mirror side by its image. Then the tracker's reseeding.
void FrontMotion::advance_crack(Front& f, const Material& m, double dt) const {
  const Grid& g = grid_;
  const double d = g.hmin();
  const std::size_t n = f.size();
  if (n < 3) return;
  std::vector<double> u(n, 0.0), v(n, 0.0);
  double w[kMaxComponents];
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = (k + n - 1) % n;
    double nx = 0.0, ny = 0.0;
    for (std::size_t l : {a, k}) {
      const std::size_t r = (l + 1) % n;
      const double dx = f.x[r] - f.x[l], dy = f.y[r] - f.y[l], len = std::hypot(dx, dy);
      if (len > 0.0) nx += dy / len, ny -= dx / len;
    }
    const double nn = std::hypot(nx, ny);
    if (!(nn > 0.0)) continue;
    double px = f.x[k] + d * nx / nn, py = f.y[k] + d * ny / nn, su = 1.0, sv = 1.0;
    // The image across a mirror side moves with the normal velocity flipped; across a
    // clamped wall with both flipped.
    const auto& cl = sides_.clamped;
    if (sides_.mirror[0] && px < g.lower[0]) px = 2 * g.lower[0] - px, su = -1.0, sv = cl[0] ? -1.0 : sv;
    if (sides_.mirror[1] && px > g.upper[0]) px = 2 * g.upper[0] - px, su = -1.0, sv = cl[1] ? -1.0 : sv;
    if (sides_.mirror[2] && py < g.lower[1]) py = 2 * g.lower[1] - py, sv = -1.0, su = cl[2] ? -1.0 : su;
    if (sides_.mirror[3] && py > g.upper[1]) py = 2 * g.upper[1] - py, sv = -1.0, su = cl[3] ? -1.0 : su;
    if (!probe(g, m, px, py, w)) continue;
    u[k] = su * w[1], v[k] = sv * w[2];
  }
  for (std::size_t k = 0; k < n; ++k) f.x[k] += dt * u[k], f.y[k] += dt * v[k];
  tracker_->reseed(f);
}

// Markers stay inside the grid (a wall or the axis is a mirror: nothing crosses it), and
// a marker within 1e-3 h of a wall lies on it (a face pressed against a wall stays there;
// what remains of the creep of the interpolated velocity is put back).
void FrontMotion::keep_in_grid(std::vector<Front>& fronts, double t_end) const {
  const Grid& g = grid_;
  const double snap = 1e-3 * g.hmin();
  const auto& wall = sides_.wall;
  // A crack's markers may go one cell beyond a mirror side (its image continues there; the
  // tracker interpolates from the ghost nodes), never beyond an open one.
  const auto& mirror = sides_.mirror;
  const double h = g.hmin();
  for (auto& f : fronts) {
    const double lo0 = g.lower[0] - (f.crack && mirror[0] ? h : 0.0), hi0 = g.upper[0] + (f.crack && mirror[1] ? h : 0.0);
    const double lo1 = g.lower[1] - (f.crack && mirror[2] ? h : 0.0), hi1 = g.upper[1] + (f.crack && mirror[3] ? h : 0.0);
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (!std::isfinite(f.x[k]) || !std::isfinite(f.y[k]))
        throw RunError("front '" + f.name + "' marker " + std::to_string(k) + " became non-finite at t = " +
                       std::to_string(t_end) + " s");
      f.x[k] = std::clamp(f.x[k], lo0, hi0);
      f.y[k] = std::clamp(f.y[k], lo1, hi1);
      if (f.crack) continue;
      if (wall[0] && f.x[k] < g.lower[0] + snap) f.x[k] = g.lower[0];
      if (wall[1] && f.x[k] > g.upper[0] - snap) f.x[k] = g.upper[0];
      if (wall[2] && f.y[k] < g.lower[1] + snap) f.y[k] = g.lower[1];
      if (wall[3] && f.y[k] > g.upper[1] - snap) f.y[k] = g.upper[1];
    }
  }
}

void FrontMotion::node_velocity(const Material& m, std::vector<double>& u, std::vector<double>& v) const {
  const Grid& g = grid_;
  const double far = band_cells_ * g.hmin();
  const auto& V = m.solver->vertices();
  // Every vertex is its own: a parallel loop gives the same numbers on any thread count.
  const std::ptrdiff_t n = std::ptrdiff_t(g.node_count());
  u.resize(std::size_t(n));
  v.resize(std::size_t(n));
#pragma omp parallel for schedule(static) if (n >= kThreadedVertices)
  for (std::ptrdiff_t p = 0; p < n; ++p) u[std::size_t(p)] = v[std::size_t(p)] = 0.0;
#pragma omp parallel for schedule(static) if (n >= kThreadedVertices)
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      const std::size_t p = g.node(i, j);
      if (!(m.phi[p] < far)) continue;
      u[p] = V.U[1][p] / V.U[0][p];
      v[p] = V.U[2][p] / V.U[0][p];
    }
  // Free-surface ghosts: the velocity extrapolated along the normal by the parabola through
  // three probes inside (h, 2 h and 3 h below the interface point), not the ghost's own
  // (the mirror image's) velocity. A reflected field is even about the surface, so
  // interpolating it at the front gives u_s - O(h du_n/dn): a front that lags a stretching
  // surface and loses volume at first order (the Taylor mushroom). The parabola's error is
  // O(h^3 d3u/dn3); a straight line through 1.5 h and 3 h left O(h^2 d2u/dn2) and lost
  // 0.24 / 0.14 % of the Taylor cylinder's mass at 40 / 60 cells (the parabola: 0.011 /
  // 0.005 %).
  if (extrapolate_ && m.free_ghost.size() == g.node_count()) {
    const double h = g.hmin(), d1 = h, d2 = 2.0 * h, d3 = 3.0 * h;
#pragma omp parallel for schedule(dynamic, 4)
    for (int j = 0; j <= g.cells[1]; ++j) {
      double w1[kMaxComponents], w2[kMaxComponents], w3[kMaxComponents];
      for (int i = 0; i <= g.cells[0]; ++i) {
        const std::size_t p = g.node(i, j);
        const double ph = m.phi[p];
        if (!(ph > 0.0 && ph < far) || !m.free_ghost[p]) continue;
        double nx = (m.phi[g.node(i + 1, j)] - m.phi[g.node(i - 1, j)]) / (2 * g.h(0));
        double ny = (m.phi[g.node(i, j + 1)] - m.phi[g.node(i, j - 1)]) / (2 * g.h(1));
        const double nn = std::hypot(nx, ny);
        if (!(nn > 1e-6)) continue;
        nx /= nn, ny /= nn;
        const double xi = g.xn(i) - ph * nx, yi = g.yn(j) - ph * ny;
        if (!probe(g, m, xi - d1 * nx, yi - d1 * ny, w1) || !probe(g, m, xi - d2 * nx, yi - d2 * ny, w2) ||
            !probe(g, m, xi - d3 * nx, yi - d3 * ny, w3))
          continue;
        // Lagrange weights at depth z = -phi (the vertex, outside; at most 2 h out).
        const double z = -std::min(ph, 2.0 * h);
        const double l1 = (z - d2) * (z - d3) / ((d1 - d2) * (d1 - d3));
        const double l2 = (z - d1) * (z - d3) / ((d2 - d1) * (d2 - d3));
        const double l3 = (z - d1) * (z - d2) / ((d3 - d1) * (d3 - d2));
        u[p] = l1 * w1[1] + l2 * w2[1] + l3 * w3[1];
        v[p] = l1 * w1[2] + l2 * w2[2] + l3 * w3[2];
      }
    }
  }
  // On the axis and on a wall the normal velocity is zero: the solver's own value there is
  // only close to zero (a wall at r = const is no exact mirror in r-z), and markers on the
  // wall would creep off it, turning the face pressed against the wall into an interface.
  const auto& mirror = sides_.mirror;
  for (int j = 0; j <= g.cells[1]; ++j) {
    if (mirror[0]) u[g.node(0, j)] = 0.0;
    if (mirror[1]) u[g.node(g.cells[0], j)] = 0.0;
  }
  for (int i = 0; i <= g.cells[0]; ++i) {
    if (mirror[2]) v[g.node(i, 0)] = 0.0;
    if (mirror[3]) v[g.node(i, g.cells[1])] = 0.0;
  }
  // Ghost nodes by the solver's own boundary rules (mirror images at the axis and walls,
  // the normal component odd; copies at open sides; wraps at periodic ones): the tracker
  // interpolates across the sides from them.
  m.solver->halo().exchange_velocity(u, v);
}

}  // namespace crater::multimaterial
