#include "solve/multimaterial/budgets.hpp"

#include "core/levelset.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

MaterialBudget budget_of(const Grid& g, const Material& m, const std::vector<double>& phi, double eps,
                         bool with_elastic) {
  std::vector<double> mx(std::size_t(g.cells[0] + 1));
  for (int i = 0; i <= g.cells[0]; ++i) mx[std::size_t(i)] = se_moment(g, 0, i);
  const auto& V = m.solver->vertices();
  const int nc = m.physics->components();
  double U[kMaxComponents];
  MaterialBudget b;
  for (int j = 0; j <= g.cells[1]; ++j) {
    const double my = se_moment(g, 1, j);
    for (int i = 0; i <= g.cells[0]; ++i) {
      const std::size_t p = g.node(i, j);
      const double w = mx[std::size_t(i)] * my * heaviside(-phi[p], eps);
      if (w == 0.0) continue;
      const double rho = V.U[0][p], mu = V.U[1][p], mv = V.U[2][p];
      b.mass += w * rho;
      b.momentum_x += w * mu;
      b.momentum_y += w * mv;
      b.energy += w * V.U[3][p];
      b.kinetic += w * 0.5 * (mu * mu + mv * mv) / rho;
      b.volume += w;
      if (!with_elastic) continue;
      for (int c = 0; c < nc; ++c) U[c] = V.U[c][p];
      b.elastic += w * m.iface->elastic_energy(U);
    }
  }
  return b;
}

std::vector<MaterialBudget> budgets(const Grid& g, const std::vector<Material>& mats) {
  const double eps = kHeavisideWidthCells * g.hmin();
  std::vector<MaterialBudget> out(mats.size() + 1);
  for (std::size_t q = 0; q < mats.size(); ++q) {
    const MaterialBudget b = budget_of(g, mats[q], mats[q].phi, eps);
    out[q] = b;
    MaterialBudget& t = out.back();
    t.mass += b.mass, t.momentum_x += b.momentum_x, t.momentum_y += b.momentum_y;
    t.energy += b.energy, t.kinetic += b.kinetic, t.volume += b.volume;
  }
  return out;
}

namespace {

// Per material, then their sum.
void append_with_total(std::vector<double>& row, const std::vector<std::array<double, 5>>& per_material) {
  std::array<double, 5> total{};
  for (const auto& o : per_material) {
    row.insert(row.end(), o.begin(), o.end());
    for (std::size_t k = 0; k < o.size(); ++k) total[k] += o[k];
  }
  row.insert(row.end(), total.begin(), total.end());
}

// The per-material figures of group `group` of a row (0: content, 1: outflow, 2: walls);
// zeros where the row has no such group (a log written before the group existed).
std::vector<std::array<double, 5>> group_of_row(const std::vector<double>& row, std::size_t materials,
                                                std::size_t group) {
  std::vector<std::array<double, 5>> out(materials, std::array<double, 5>{});
  const std::size_t start = 2 + 5 * (materials + 1) * group;
  if (row.size() < start + 5 * materials) return out;
  for (std::size_t q = 0; q < materials; ++q)
    for (std::size_t k = 0; k < 5; ++k) out[q][k] = row[start + 5 * q + k];
  return out;
}

}  // namespace

std::vector<double> budget_row(double t, double cycle, const std::vector<MaterialBudget>& bs,
                               const std::vector<std::array<double, 5>>& outflow,
                               const std::vector<std::array<double, 5>>& wall) {
  std::vector<double> row = {t, cycle};
  for (const auto& b : bs) row.insert(row.end(), {b.mass, b.momentum_x, b.momentum_y, b.energy, b.kinetic});
  append_with_total(row, outflow);
  append_with_total(row, wall);
  return row;
}

std::vector<std::array<double, 5>> outflow_of_row(const std::vector<double>& row, std::size_t materials) {
  return group_of_row(row, materials, 1);
}

std::vector<std::array<double, 5>> wall_of_row(const std::vector<double>& row, std::size_t materials) {
  return group_of_row(row, materials, 2);
}

std::vector<std::string> budget_columns(const std::vector<Material>& mats) {
  std::vector<std::string> c = {"time", "cycle"};
  std::vector<std::string> who;
  for (const auto& m : mats) who.push_back(m.name);
  who.push_back("total");
  for (const char* prefix : {"", "outflow_", "wall_"})
    for (const auto& w : who)
      for (const char* q : {"mass", "momentum_x", "momentum_y", "energy", "kinetic"})
        c.push_back(w + "_" + prefix + q);
  return c;
}

void BudgetLog::append(const std::vector<double>& row) {
  if (flushed) data.clear(), flushed = false;
  data.insert(data.end(), row.begin(), row.end());
}

std::vector<std::vector<double>> BudgetLog::rows() const {
  std::vector<std::vector<double>> out;
  const std::size_t nc = columns.size();
  for (std::size_t k = 0; nc > 0 && k + nc <= data.size(); k += nc)
    out.emplace_back(data.begin() + std::ptrdiff_t(k), data.begin() + std::ptrdiff_t(k + nc));
  return out;
}

}  // namespace crater::multimaterial
