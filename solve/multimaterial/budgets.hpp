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
  double elastic = 0;  // s:s/(4G), part of the internal energy (diagnostics: with_elastic)
};

// Budget of m with the level set phi, smoothed Heaviside of half width eps (0: sharp); the
// elastic energy only with_elastic (a call into the material per vertex: without it the
// spall scene's budgets and correction took 17 % of a 0.05 mm run).
MaterialBudget budget_of(const Grid& g, const Material& m, const std::vector<double>& phi, double eps,
                         bool with_elastic = false);
// Per material (with its own level set, smoothed), then the total.
std::vector<MaterialBudget> budgets(const Grid& g, const std::vector<Material>& mats);
// Row of the log: time, cycle, then per material and the total: mass, momentum_x,
// momentum_y, energy, kinetic; then per material and the total the same five as
// outflow_<q>: what has left through the open sides since t = 0, then the same five as
// wall_<q>: what the walls took since t = 0 (boundary_outflow.hpp; appended after the
// outflow so that the older columns keep their places).
std::vector<double> budget_row(double t, double cycle, const std::vector<MaterialBudget>& b,
                               const std::vector<std::array<double, 5>>& outflow,
                               const std::vector<std::array<double, 5>>& wall);
std::vector<std::string> budget_columns(const std::vector<Material>& mats);
// The outflow and wall totals of a log row (per material), the inverse of budget_row's
// tail; zeros where the row has no wall columns.
std::vector<std::array<double, 5>> outflow_of_row(const std::vector<double>& row, std::size_t materials);
std::vector<std::array<double, 5>> wall_of_row(const std::vector<double>& row, std::size_t materials);

// Per-step budget rows since the last checkpoint: the checkpoint's time series
// /series/multimaterial/budget (columns: budget_columns), so that a restart reproduces
// them bit for bit and a reader concatenates a run's rows over its checkpoints.
struct BudgetLog {
  std::vector<std::string> columns;
  std::vector<double> data;  // row-major, columns.size() values a row
  bool flushed = true;  // a checkpoint was written (or read) since the last row
  void append(const std::vector<double>& row);
  std::vector<std::vector<double>> rows() const;
};

}  // namespace crater::multimaterial
