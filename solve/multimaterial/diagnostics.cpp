#include "solve/multimaterial/diagnostics.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

StepDiagnostics::StepDiagnostics(const Scene& scene, const Grid& grid) : grid_(grid) {
  for (const auto& b : scene.bodies) body_names_.push_back(b.name);
}

StepDiagnostics::~StepDiagnostics() {
  if (out_) std::fclose(out_);
}

void StepDiagnostics::before_coupling(const std::vector<Material>& mats) {
  const double heps = kHeavisideWidthCells * grid_.hmin();
  pre_.resize(mats.size()), pre_s_.resize(mats.size());
  for (std::size_t q = 0; q < mats.size(); ++q)
    pre_[q] = budget_of(grid_, mats[q], mats[q].phi, heps), pre_s_[q] = budget_of(grid_, mats[q], mats[q].phi, 0.0);
}

void StepDiagnostics::after_coupling(const std::vector<Material>& mats) {
  const double heps = kHeavisideWidthCells * grid_.hmin();
  fill_.resize(mats.size()), fill_s_.resize(mats.size());
  mass_all_.resize(mats.size()), energy_all_.resize(mats.size());
  for (std::size_t q = 0; q < mats.size(); ++q) {
    fill_[q] = budget_of(grid_, mats[q], mats[q].phi, heps), fill_s_[q] = budget_of(grid_, mats[q], mats[q].phi, 0.0);
    mass_all_[q] = mats[q].solver->integral(0), energy_all_[q] = mats[q].solver->integral(3);
  }
}

void StepDiagnostics::after_march(const std::vector<Material>& mats) {
  const double heps = kHeavisideWidthCells * grid_.hmin();
  adv_.resize(mats.size()), adv_s_.resize(mats.size()), phi_old_.resize(mats.size());
  for (std::size_t q = 0; q < mats.size(); ++q) {
    adv_[q] = budget_of(grid_, mats[q], mats[q].phi, heps), adv_s_[q] = budget_of(grid_, mats[q], mats[q].phi, 0.0);
    phi_old_[q] = mats[q].phi;
  }
}

void StepDiagnostics::after_step(const std::vector<Material>& mats, const std::vector<Front>& fronts, double t_end) {
  if (!out_) {
    const std::string path = folder_ + "/step_budgets.csv";
    out_ = std::fopen(path.c_str(), "a");
    if (!out_) throw RunError(path + ": cannot open the step budget diagnostics ([diagnostics] step_budgets)");
    if (std::ftell(out_) == 0)
      std::fprintf(out_, "mat,t,M_H,M_sharp,M_poly,V_H,V_sharp,V_poly,E_H,K_H,W_el_H,E_sharp,K_sharp,dM_fill,dE_fill,"
                         "dM_adv,dE_adv,dM_move,dE_move,dMs_fill,dEs_fill,dMs_adv,dEs_adv,dMs_move,dEs_move,"
                         "dM_all_adv,dE_all_adv,m_in,e_in,m_out,e_out\n");
  }
  const Grid& g = grid_;
  const double heps = kHeavisideWidthCells * g.hmin();
  for (std::size_t q = 0; q < mats.size(); ++q) {
    const Material& m = mats[q];
    const MaterialBudget b = budget_of(g, m, m.phi, heps, true), bs = budget_of(g, m, m.phi, 0.0);
    double vpoly = 0.0;  // int x dA = sum over links of dy (x0^2 + x0 x1 + x1^2) / 6
    for (const auto& f : fronts)
      for (int bd : m.bodies)
        if (f.body == body_names_[std::size_t(bd)]) {
          const std::size_t n = f.size();
          double a = 0.0;
          for (std::size_t k = 0; k < f.link_count(); ++k) {
            const std::size_t l = (k + 1) % n;
            if (g.axisymmetric())
              a += (f.y[l] - f.y[k]) * (f.x[k] * f.x[k] + f.x[k] * f.x[l] + f.x[l] * f.x[l]) / 6.0;
            else
              a += 0.5 * (f.x[k] * f.y[l] - f.x[l] * f.y[k]);
          }
          vpoly += std::fabs(a);
        }
    const double rho0 = m.models.density;
    // Sharp front motion split into vertices entering and leaving the region.
    double m_in = 0, e_in = 0, m_out = 0, e_out = 0;
    const auto& V = m.solver->vertices();
    for (int j = 0; j <= g.cells[1]; ++j)
      for (int i = 0; i <= g.cells[0]; ++i) {
        const std::size_t p = g.node(i, j);
        const bool was = phi_old_[q][p] <= 0.0, is = m.phi[p] <= 0.0;
        if (was == is) continue;
        const double w = se_moment(g, 0, i) * se_moment(g, 1, j);
        if (is) m_in += w * V.U[0][p], e_in += w * V.U[3][p];
        else m_out += w * V.U[0][p], e_out += w * V.U[3][p];
      }
    std::fprintf(out_, "%zu,%.9e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,"
                       "%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n",
                 q, t_end, b.mass, bs.mass, rho0 * vpoly, b.volume, bs.volume, vpoly, b.energy, b.kinetic, b.elastic,
                 bs.energy, bs.kinetic, fill_[q].mass - pre_[q].mass, fill_[q].energy - pre_[q].energy,
                 adv_[q].mass - fill_[q].mass, adv_[q].energy - fill_[q].energy, b.mass - adv_[q].mass,
                 b.energy - adv_[q].energy, fill_s_[q].mass - pre_s_[q].mass, fill_s_[q].energy - pre_s_[q].energy,
                 adv_s_[q].mass - fill_s_[q].mass, adv_s_[q].energy - fill_s_[q].energy, bs.mass - adv_s_[q].mass,
                 bs.energy - adv_s_[q].energy, m.solver->integral(0) - mass_all_[q],
                 m.solver->integral(3) - energy_all_[q], m_in, e_in, m_out, e_out);
  }
  std::fflush(out_);
}

}  // namespace crater::multimaterial
