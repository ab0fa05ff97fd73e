#include "solve/multimaterial/conservation_correction.hpp"

#include <algorithm>
#include <cmath>

#include "core/levelset.hpp"
#include "solve/cese/level.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

namespace {

// Share of a step's mass defect put back at once (the rest waits): a vertex's density may
// change by at most this fraction per step.
constexpr double kMaxMassScale = 0.05;
// A vertex keeps at least this share of its internal energy when energy is taken out.
constexpr double kKeepInternal = 0.5;
// The axial velocity change of a step's momentum correction: at most this share of the
// band's mean signal speed (about 60 m/s in aluminium); the rest waits. make spall at 0.333
// mm: with 1e-3 the held-back momentum reached 20.9 % of the initial along the way, with
// 1e-2 it never exceeds 3e-12 % (crater 5.43 mm deep against 5.54).
constexpr double kMaxVelocityStep = 1e-2;

// The band of a material: the vertices the correction may change, their budget weights and
// the band's mass, energy and axial momentum.
struct Band {
  std::vector<std::size_t> p;
  std::vector<double> w;
  double M = 0.0, E = 0.0, P = 0.0;
};

void scale_state(cese::Level& V, int nc, std::size_t p, double f) {
  for (int c = 0; c < nc; ++c) V.U[c][p] *= 1.0 + f, V.Ux[c][p] *= 1.0 + f, V.Uy[c][p] *= 1.0 + f;
}

// An axial velocity change dv at vertex p, the internal energy kept; returns the energy
// density it added.
double add_axial_velocity(cese::Level& V, std::size_t p, double dv) {
  const double rho = V.U[0][p], v = V.U[2][p] / rho;
  const double dk = rho * (v * dv + 0.5 * dv * dv);
  V.U[3][p] += dk;
  V.Ux[3][p] += dv * V.Ux[2][p] + 0.5 * dv * dv * V.Ux[0][p];
  V.Uy[3][p] += dv * V.Uy[2][p] + 0.5 * dv * dv * V.Uy[0][p];
  V.U[2][p] += rho * dv;
  V.Ux[2][p] += dv * V.Ux[0][p];
  V.Uy[2][p] += dv * V.Uy[0][p];
  return dk;
}

// Adds the energy density d at vertex p, limited so that the vertex keeps kKeepInternal of
// its internal energy and stays admissible; returns what it added.
double add_energy(const Physics& ph, cese::Level& V, int nc, std::size_t p, double d) {
  const double rho = V.U[0][p];
  const double kin = 0.5 * (V.U[1][p] * V.U[1][p] + V.U[2][p] * V.U[2][p]) / rho;
  const double internal = V.U[3][p] - kin;
  if (d < 0.0) d = std::max(d, -kKeepInternal * std::max(internal, 0.0));
  if (d == 0.0) return 0.0;
  double U[kMaxComponents];
  const double* pu[kMaxComponents];
  for (int c = 0; c < nc; ++c) U[c] = V.U[c][p], pu[c] = U + c;
  U[3] += d;
  if (ph.first_inadmissible(1, pu) >= 0) return 0.0;
  V.U[3][p] = U[3];
  return d;
}

// The signal speed at each band vertex.
std::vector<double> band_signal_speeds(const Physics& ph, const cese::Level& V, const Band& b) {
  const std::size_t n = b.p.size();
  std::vector<double> sb(n), xb(n, 0.0);
  std::vector<std::vector<double>> ub(std::size_t(ph.components()), std::vector<double>(n));
  const double* up[kMaxComponents];
  for (int c = 0; c < ph.components(); ++c) {
    for (std::size_t k = 0; k < n; ++k) ub[std::size_t(c)][k] = V.U[c][b.p[k]];
    up[c] = ub[std::size_t(c)].data();
  }
  ph.signal_speeds(PointRow{int(n), up, up, up, xb.data(), 0.0}, nullptr, nullptr, sb.data());
  return sb;
}

}  // namespace

void ConservationCorrection::start(const std::vector<Material>& mats) {
  const double eps = kHeavisideWidthCells * grid_.hmin();
  start_.resize(mats.size());
  held_mass_.resize(mats.size(), 0.0);
  held_energy_.resize(mats.size(), 0.0);
  held_momentum_y_.resize(mats.size(), 0.0);
  for (std::size_t q = 0; q < mats.size(); ++q) start_[q] = budget_of(grid_, mats[q], mats[q].phi, eps);
}

void ConservationCorrection::apply(std::vector<Material>& mats, const StepFlows& fl, double dt) {
  const Grid& g = grid_;
  const double h = g.hmin(), eps = kHeavisideWidthCells * h, inner = 2.0 * h;
  std::vector<double> mx(std::size_t(g.cells[0] + 1));
  for (int i = 0; i <= g.cells[0]; ++i) mx[std::size_t(i)] = se_moment(g, 0, i);
  for (std::size_t q = 0; q < mats.size(); ++q) {
    Material& m = mats[q];
    auto& V = m.solver->vertices();
    const int nc = m.physics->components();
    const MaterialBudget now = budget_of(g, m, m.phi, eps);
    double dM = start_[q].mass - fl.mass_out[q] - now.mass + held_mass_[q];
    double dE = start_[q].energy + fl.power[q] * dt - fl.energy_out[q] - now.energy + held_energy_[q];
    double dP = start_[q].momentum_y + fl.force_y[q] * dt - fl.momentum_y_out[q] - now.momentum_y +
                held_momentum_y_[q];
    // The band: vertices the budget counts that lie within two cells inside the front. Inside
    // (the default) only the region's own (the next fill overwrites what a ghost were given),
    // none within two cells of an open side (what crosses it is the outflow's) unless the
    // region has no other: a body on its way out through an open side (the 3 mm plate's
    // glass: 3.2 % of its mass and 60 J of its energy held back for good at 0.333 mm as it
    // left through the grid's bottom).
    Band b;
    auto gather = [&](bool spare_open_sides) {
      for (int j = 0; j <= g.cells[1]; ++j) {
        const double my = se_moment(g, 1, j);
        if (spare_open_sides && ((open_[2] && j < 3) || (open_[3] && j > g.cells[1] - 3))) continue;
        for (int i = 0; i <= g.cells[0]; ++i) {
          if (spare_open_sides && ((open_[0] && i < 3) || (open_[1] && i > g.cells[0] - 3))) continue;
          const std::size_t p = g.node(i, j);
          const double ph = m.phi[p];
          if (!(ph > -inner && ph < (inside_ ? 0.0 : eps))) continue;
          const double w = mx[std::size_t(i)] * my * heaviside(-ph, eps);
          if (w <= 0.0) continue;
          b.p.push_back(p), b.w.push_back(w);
          b.M += w * V.U[0][p], b.E += w * V.U[3][p], b.P += w * V.U[2][p];
        }
      }
    };
    gather(inside_);
    if (inside_ && b.p.empty()) gather(false);
    if (b.p.empty() || !(b.M > 0.0)) {
      held_mass_[q] = dM, held_energy_[q] = dE, held_momentum_y_[q] = dP;
      continue;
    }
    const std::size_t nb = b.p.size();
    // Mass: scale the band's states by 1 + f (velocity, specific energies kept).
    double M = b.M;
    const double f = std::clamp(dM / M, -kMaxMassScale, kMaxMassScale);
    for (std::size_t p : b.p) scale_state(V, nc, p, f);
    held_mass_[q] = dM - f * M;
    dE -= f * b.E;
    dP -= f * b.P;
    M *= 1.0 + f;
    // Axial momentum: a uniform axial velocity change dv of the band, at most
    // kMaxVelocityStep of its mean signal speed, its kinetic energy added to the energy (the
    // internal energy kept; the energy correction below sees it).
    if (!momentum_) {
      held_momentum_y_[q] = 0.0;
    } else {
      const std::vector<double> sb = band_signal_speeds(*m.physics, V, b);
      double cw = 0.0;
      for (std::size_t n = 0; n < nb; ++n) cw += b.w[n] * V.U[0][b.p[n]] * sb[n];
      const double cap = kMaxVelocityStep * cw / M;
      const double dv = std::clamp(dP / M, -cap, cap);
      double dK = 0.0;
      for (std::size_t n = 0; n < nb && dv != 0.0; ++n) dK += b.w[n] * add_axial_velocity(V, b.p[n], dv);
      held_momentum_y_[q] = dP - dv * M;
      dE -= dK;
    }
    // Energy: a uniform change of specific internal energy, each vertex keeping
    // kKeepInternal of its internal energy and staying admissible.
    const double de = dE / M;
    double applied = 0.0;
    for (std::size_t n = 0; n < nb; ++n) applied += b.w[n] * add_energy(*m.physics, V, nc, b.p[n], V.U[0][b.p[n]] * de);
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
