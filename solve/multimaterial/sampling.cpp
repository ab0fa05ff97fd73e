#include "solve/multimaterial/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater::multimaterial {

double phi_at(const Grid& g, const Material& m, double x, double y) {
  const double fx = (x - g.lower[0]) / g.h(0), fy = (y - g.lower[1]) / g.h(1);
  const int i = std::clamp(int(std::floor(fx)), -g.ghost, g.cells[0] + g.ghost - 1);
  const int j = std::clamp(int(std::floor(fy)), -g.ghost, g.cells[1] + g.ghost - 1);
  const double a = std::clamp(fx - i, 0.0, 1.0), b = std::clamp(fy - j, 0.0, 1.0);
  const double* p = m.phi.data();
  return (1 - a) * (1 - b) * p[g.node(i, j)] + a * (1 - b) * p[g.node(i + 1, j)] +
         (1 - a) * b * p[g.node(i, j + 1)] + a * b * p[g.node(i + 1, j + 1)];
}

bool probe(const Grid& g, const Material& m, double x, double y, double* w) {
  const int nc = m.physics->components();
  const std::size_t nw = m.primitive_names.size();
  const double fx = (x - g.lower[0]) / g.h(0), fy = (y - g.lower[1]) / g.h(1);
  const int i = std::clamp(int(std::floor(fx)), 0, g.cells[0] - 1);
  const int j = std::clamp(int(std::floor(fy)), 0, g.cells[1] - 1);
  const double a = std::clamp(fx - i, 0.0, 1.0), b = std::clamp(fy - j, 0.0, 1.0);
  const auto& V = m.solver->vertices();
  double U[kMaxComponents], wc[kMaxComponents];
  double sum = 0;
  for (std::size_t c = 0; c < nw; ++c) w[c] = 0.0;
  const int di[4] = {0, 1, 0, 1}, dj[4] = {0, 0, 1, 1};
  const double wt[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  for (int k = 0; k < 4; ++k) {
    const std::size_t p = g.node(i + di[k], j + dj[k]);
    if (m.phi[p] > 0.0 || wt[k] <= 0.0) continue;
    for (int c = 0; c < nc; ++c) U[c] = V.U[c][p];
    m.physics->to_primitive(U, wc);
    for (std::size_t c = 0; c < nw; ++c) w[c] += wt[k] * wc[c];
    sum += wt[k];
  }
  if (sum > 1e-3) {
    for (std::size_t c = 0; c < nw; ++c) w[c] /= sum;
    return true;
  }
  const int ic = int(std::lround(fx)), jc = int(std::lround(fy));
  double best = std::numeric_limits<double>::infinity();
  std::size_t bp = 0;
  for (int jj = std::max(0, jc - 2); jj <= std::min(g.cells[1], jc + 2); ++jj)
    for (int ii = std::max(0, ic - 2); ii <= std::min(g.cells[0], ic + 2); ++ii) {
      const std::size_t p = g.node(ii, jj);
      if (m.phi[p] > 0.0) continue;
      const double d = (ii - fx) * (ii - fx) + (jj - fy) * (jj - fy);
      if (d < best) best = d, bp = p;
    }
  if (!std::isfinite(best)) return false;
  for (int c = 0; c < nc; ++c) U[c] = V.U[c][bp];
  m.physics->to_primitive(U, w);
  return true;
}

double se_moment(const Grid& g, int axis, int i) {
  const double h = g.h(axis), xv = g.lower[axis] + i * h;
  const double a = std::max(xv - 0.5 * h, g.lower[axis]);
  const double b = std::min(xv + 0.5 * h, g.upper[axis]);
  if (axis == 0 && g.axisymmetric()) return 0.5 * (b * b - a * a);
  return b - a;
}

}  // namespace crater::multimaterial
