#include "solve/multimaterial/boundary_outflow.hpp"

#include "core/levelset.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

BoundaryOutflow::BoundaryOutflow(const Grid& grid, const cese::Boundaries& bc, std::size_t materials)
    : grid_(grid), start_(materials, Outflow{}), wall_start_(materials, Outflow{}), totals_(materials, Outflow{}),
      wall_totals_(materials, Outflow{}) {
  for (std::size_t k = 0; k < 4; ++k) {
    const cese::Boundary kind = bc[k].kind;
    open_[k] = kind == cese::Boundary::outflow;
    // The r = 0 axis is a mirror too, but its face has no area: it passes nothing.
    wall_[k] = cese::is_rigid_wall(kind);
  }
}

Outflow BoundaryOutflow::rate(const Material& m, const std::array<bool, 4>& sides) const {
  const Grid& g = grid_;
  const Physics& P = *m.physics;
  const int nc = P.components();
  const auto& V = m.solver->vertices();
  const double eps = kHeavisideWidthCells * g.hmin();
  double U[kMaxComponents], Ux[kMaxComponents], Uy[kMaxComponents];
  double buf[7][kMaxComponents];
  const double *Up[kMaxComponents], *Uxp[kMaxComponents], *Uyp[kMaxComponents];
  double* o[7][kMaxComponents];
  for (int c = 0; c < nc; ++c) {
    Up[c] = &U[c], Uxp[c] = &Ux[c], Uyp[c] = &Uy[c];
    for (int f = 0; f < 7; ++f) o[f][c] = &buf[f][c];
  }
  const PointTerms terms{o[0], o[1], o[2], o[3], o[4], o[5], o[6]};
  Outflow out{};
  // Adds the outward flux through the face of vertex (i, j) on side `side`.
  auto add = [&](int side, int i, int j) {
    const std::size_t p = g.node(i, j);
    const double h = heaviside(-m.phi[p], eps);
    if (h == 0.0) return;
    for (int c = 0; c < nc; ++c) U[c] = V.U[c][p], Ux[c] = V.Ux[c][p], Uy[c] = V.Uy[c][p];
    double x = g.xn(i);
    const PointRow row{1, Up, Uxp, Uyp, &x, g.yn(j)};
    P.point_terms(row, terms, SourceSetting{false});
    const bool along_x = side < 2;
    const double sign = side % 2 == 0 ? -1.0 : 1.0;
    // The face: along y at x = const (r-weighted by the side's radius in r-z), along x at
    // y = const (the r-weighted moment of the vertex's element).
    double face = along_x ? se_moment(g, 1, j) : se_moment(g, 0, i);
    if (along_x && g.axisymmetric()) face *= x;
    const double w = sign * face * h;
    const double* F = along_x ? buf[1] : buf[2];  // F or G of point_terms
    const double un = (along_x ? U[1] : U[2]) / U[0];
    out[0] += w * F[0];
    out[1] += w * F[1];
    out[2] += w * F[2];
    out[3] += w * F[3];
    out[4] += w * 0.5 * (U[1] * U[1] + U[2] * U[2]) / U[0] * un;
  };
  for (int j = 0; j <= g.cells[1]; ++j) {
    if (sides[0]) add(0, 0, j);
    if (sides[1]) add(1, g.cells[0], j);
  }
  for (int i = 0; i <= g.cells[0]; ++i) {
    if (sides[2]) add(2, i, 0);
    if (sides[3]) add(3, i, g.cells[1]);
  }
  return out;
}

void BoundaryOutflow::before_march(const std::vector<Material>& mats) {
  for (std::size_t q = 0; q < mats.size(); ++q) {
    if (any_open_side()) start_[q] = rate(mats[q], open_);
    if (any_wall_side()) wall_start_[q] = rate(mats[q], wall_);
  }
}

void BoundaryOutflow::after_march(const std::vector<Material>& mats, double dt) {
  auto accumulate = [dt](Outflow& total, const Outflow& start, const Outflow& end) {
    for (std::size_t k = 0; k < end.size(); ++k) total[k] += 0.5 * (start[k] + end[k]) * dt;
  };
  for (std::size_t q = 0; q < mats.size(); ++q) {
    if (any_open_side()) accumulate(totals_[q], start_[q], rate(mats[q], open_));
    if (any_wall_side()) accumulate(wall_totals_[q], wall_start_[q], rate(mats[q], wall_));
  }
}

}  // namespace crater::multimaterial
