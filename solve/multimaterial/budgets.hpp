#pragma once
// Stage "budgets": per material and in total, mass, momentum, energy and kinetic energy
// integrated over the material's region (the r-weighted solution-element moments of the
// vertices, weighted by a smoothed Heaviside of the level set), one row per step.
#include <array>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

struct MaterialBudget {
  double mass = 0, momentum_x = 0, momentum_y = 0, energy = 0, kinetic = 0, volume = 0;
  double elastic = 0;  // s:s/(4G), part of the internal energy (diagnostics)
};

// Budget of m with the level set phi, smoothed Heaviside of half width eps (0: sharp).
MaterialBudget budget_of(const Grid& g, const Material& m, const std::vector<double>& phi, double eps);
// Per material (with its own level set, smoothed), then the total.
std::vector<MaterialBudget> budgets(const Grid& g, const std::vector<Material>& mats);
// Row of the log: time, cycle, then per material and the total: mass, momentum_x,
// momentum_y, energy, kinetic.
std::vector<double> budget_row(double t, double cycle, const std::vector<MaterialBudget>& b);
std::vector<std::string> budget_columns(const std::vector<Material>& mats);

// Per-step budget rows since the last checkpoint, kept in node-sized registry arrays so
// that they are checkpointed and a restart reproduces them bit for bit. Row: see
// budget_row.
struct BudgetLog {
  static constexpr int kArrays = 4;
  std::array<std::vector<double>, kArrays> data;  // [0][0] rows, [0][1] columns, rows after
  bool flushed = true;  // a checkpoint was written (or read) since the last row
  void append(const std::vector<double>& row);
  std::vector<std::vector<double>> rows() const;
};

}  // namespace crater::multimaterial
