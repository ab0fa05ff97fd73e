#include "solve/multimaterial/budgets.hpp"

#include "core/levelset.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

MaterialBudget budget_of(const Grid& g, const Material& m, const std::vector<double>& phi, double eps) {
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

std::vector<double> budget_row(double t, double cycle, const std::vector<MaterialBudget>& bs) {
  std::vector<double> row = {t, cycle};
  for (const auto& b : bs) row.insert(row.end(), {b.mass, b.momentum_x, b.momentum_y, b.energy, b.kinetic});
  return row;
}

std::vector<std::string> budget_columns(const std::vector<Material>& mats) {
  std::vector<std::string> c = {"time", "cycle"};
  std::vector<std::string> who;
  for (const auto& m : mats) who.push_back(m.name);
  who.push_back("total");
  for (const auto& w : who)
    for (const char* q : {"mass", "momentum_x", "momentum_y", "energy", "kinetic"}) c.push_back(w + "_" + q);
  return c;
}

void BudgetLog::append(const std::vector<double>& row) {
  const std::size_t cap = data[0].size();
  if (cap < 4) return;
  std::size_t rows = std::size_t(data[0][0]);
  const std::size_t cols = row.size();
  if (flushed) rows = 0, flushed = false;
  const std::size_t start = 2 + rows * cols;
  if (start + cols > cap * kArrays) return;  // full: rows beyond are dropped
  for (std::size_t c = 0; c < cols; ++c) {
    const std::size_t k = start + c;
    data[k / cap][k % cap] = row[c];
  }
  data[0][0] = double(rows + 1);
  data[0][1] = double(cols);
}

std::vector<std::vector<double>> BudgetLog::rows() const {
  std::vector<std::vector<double>> out;
  const std::size_t cap = data[0].size();
  if (cap < 4) return out;
  const std::size_t rows = std::size_t(data[0][0]), cols = std::size_t(data[0][1]);
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row(cols);
    for (std::size_t c = 0; c < cols; ++c) {
      const std::size_t k = 2 + r * cols + c;
      row[c] = data[k / cap][k % cap];
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace crater::multimaterial
