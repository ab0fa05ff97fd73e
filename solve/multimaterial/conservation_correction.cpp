#include "solve/multimaterial/conservation_correction.hpp"

#include <algorithm>
#include <cmath>

#include "core/levelset.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

namespace {

// Share of a step's mass defect put back at once (the rest waits): a vertex's density may
// change by at most this fraction per step.
constexpr double kMaxMassScale = 0.05;
// A vertex keeps at least this share of its internal energy when energy is taken out.
constexpr double kKeepInternal = 0.5;

}  // namespace

void ConservationCorrection::start(const std::vector<Material>& mats) {
  const double eps = kHeavisideWidthCells * grid_.hmin();
  start_.resize(mats.size());
  held_mass_.resize(mats.size(), 0.0);
  held_energy_.resize(mats.size(), 0.0);
  for (std::size_t q = 0; q < mats.size(); ++q) start_[q] = budget_of(grid_, mats[q], mats[q].phi, eps);
}

void ConservationCorrection::apply(std::vector<Material>& mats, const std::vector<double>& power, double dt,
                                   const std::vector<double>& outflow_mass,
                                   const std::vector<double>& outflow_energy) {
  const Grid& g = grid_;
  const double h = g.hmin(), eps = kHeavisideWidthCells * h, inner = 2.0 * h;
  std::vector<double> mx(std::size_t(g.cells[0] + 1));
  for (int i = 0; i <= g.cells[0]; ++i) mx[std::size_t(i)] = se_moment(g, 0, i);
  for (std::size_t q = 0; q < mats.size(); ++q) {
    Material& m = mats[q];
    auto& V = m.solver->vertices();
    const int nc = m.physics->components();
    const MaterialBudget now = budget_of(g, m, m.phi, eps);
    double dM = start_[q].mass - outflow_mass[q] - now.mass + held_mass_[q];
    double dE = start_[q].energy + power[q] * dt - outflow_energy[q] - now.energy + held_energy_[q];
    // The band: vertices the budget counts that lie within two cells inside the front.
    std::vector<std::size_t> band;
    std::vector<double> wt;
    double M = 0.0, E = 0.0;
    for (int j = 0; j <= g.cells[1]; ++j) {
      const double my = se_moment(g, 1, j);
      for (int i = 0; i <= g.cells[0]; ++i) {
        const std::size_t p = g.node(i, j);
        const double ph = m.phi[p];
        if (!(ph > -inner && ph < eps)) continue;
        const double w = mx[std::size_t(i)] * my * heaviside(-ph, eps);
        if (w <= 0.0) continue;
        band.push_back(p), wt.push_back(w);
        M += w * V.U[0][p], E += w * V.U[3][p];
      }
    }
    if (band.empty() || !(M > 0.0)) {
      held_mass_[q] = dM, held_energy_[q] = dE;
      continue;
    }
    // Mass: scale the band's states by 1 + f (velocity, specific energies kept).
    const double f = std::clamp(dM / M, -kMaxMassScale, kMaxMassScale);
    for (std::size_t p : band)
      for (int c = 0; c < nc; ++c) V.U[c][p] *= 1.0 + f, V.Ux[c][p] *= 1.0 + f, V.Uy[c][p] *= 1.0 + f;
    held_mass_[q] = dM - f * M;
    dE -= f * E;
    M *= 1.0 + f;
    // Energy: a uniform change de of specific internal energy, each vertex keeping half its
    // internal energy and staying admissible.
    const double de = dE / M;
    double applied = 0.0;
    double U[kMaxComponents];
    const double* pu[kMaxComponents];
    for (int c = 0; c < nc; ++c) pu[c] = U + c;
    for (std::size_t k = 0; k < band.size(); ++k) {
      const std::size_t p = band[k];
      const double rho = V.U[0][p];
      const double kin = 0.5 * (V.U[1][p] * V.U[1][p] + V.U[2][p] * V.U[2][p]) / rho;
      const double internal = V.U[3][p] - kin;
      double d = rho * de;
      if (d < 0.0) d = std::max(d, -kKeepInternal * std::max(internal, 0.0));
      if (d == 0.0) continue;
      for (int c = 0; c < nc; ++c) U[c] = V.U[c][p];
      U[3] += d;
      if (m.physics->first_inadmissible(1, pu) >= 0) continue;
      V.U[3][p] = U[3];
      applied += wt[k] * d;
    }
    held_energy_[q] = dE - applied;
  }
}

double ConservationCorrection::held_mass() const {
  double s = 0.0;
  for (double x : held_mass_) s += x;
  return s;
}

double ConservationCorrection::held_energy() const {
  double s = 0.0;
  for (double x : held_energy_) s += x;
  return s;
}

}  // namespace crater::multimaterial
