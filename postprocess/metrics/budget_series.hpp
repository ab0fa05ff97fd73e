#pragma once
// The per-step budget rows of a multimaterial run, read back from its checkpoints and
// labelled with the model's own material list (the order of the logged columns).
#include <string>
#include <vector>

#include "core/run_state.hpp"

namespace crater {

struct BudgetSeries {
  // Quantities logged per material and for the total, in this order.
  enum Quantity { mass = 0, momentum_x = 1, momentum_y = 2, energy = 3, kinetic = 4 };
  static constexpr int kQuantities = 5;

  std::vector<std::string> materials;     // the model's order; the total follows them
  // time, cycle, then per material and the total the five quantities in the grid, then
  // per material and the total the same five as what has left through the open sides
  // since t = 0 (solve/multimaterial/boundary_outflow.hpp), then (logs that have them)
  // the same five as what the walls took since t = 0.
  std::vector<std::vector<double>> rows;
  bool axisymmetric = false;              // logged integrals are per radian in r-z
  bool has_wall = false;                  // the rows carry the wall columns

  // Column of quantity q of material m (m == materials.size(): the total).
  std::size_t column(std::size_t m, Quantity q) const { return 2 + m * kQuantities + std::size_t(q); }
  double at(std::size_t row, std::size_t m, Quantity q) const { return rows[row][column(m, q)]; }
  std::size_t outflow_column(std::size_t m, Quantity q) const {
    return 2 + (materials.size() + 1 + m) * kQuantities + std::size_t(q);
  }
  double outflow(std::size_t row, std::size_t m, Quantity q) const { return rows[row][outflow_column(m, q)]; }
  std::size_t wall_column(std::size_t m, Quantity q) const {
    return 2 + (2 * (materials.size() + 1) + m) * kQuantities + std::size_t(q);
  }
  // What the walls took (0 in a log without the wall columns).
  double wall(std::size_t row, std::size_t m, Quantity q) const { return has_wall ? rows[row][wall_column(m, q)] : 0.0; }
  std::size_t groups() const { return has_wall ? 3 : 2; }
  std::size_t row_size() const { return 2 + groups() * (materials.size() + 1) * kQuantities; }
  std::size_t total() const { return materials.size(); }
};

// The budget rows one checkpoint holds (those logged since the previous checkpoint) and the
// material names, in the model's order, from the log's own column names. Reads only the
// series, not the grid fields. The only reader of the solver's log storage: adapt it here
// when that storage changes.
// has_wall: the log has the wall columns.
void budget_log_of(const std::string& checkpoint, std::vector<std::string>& materials,
                   std::vector<std::vector<double>>& rows, bool& has_wall);

// Every step's row of a run, t = 0 first, over its checkpoints; a restarted run that logged
// a cycle twice keeps the last row of that cycle.
BudgetSeries read_budget_series(const std::vector<std::string>& checkpoints);

}  // namespace crater
