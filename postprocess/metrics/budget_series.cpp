#include "postprocess/metrics/budget_series.hpp"

#include <algorithm>
#include <map>

#include "core/errors.hpp"
#include "core/checkpoint.hpp"

namespace crater {

void budget_log_of(const std::string& path, std::vector<std::string>& materials, std::vector<std::vector<double>>& rows,
                   bool& has_wall) {
  std::vector<std::string> columns;
  std::vector<double> data;
  read_checkpoint_series(path, "multimaterial/budget", columns, data);
  // Columns: time, cycle, then <material>_<quantity> for every material in the model's
  // order and for "total" (multimaterial::budget_columns): the names label the figures.
  materials.clear();
  const std::size_t q = BudgetSeries::kQuantities;
  for (std::size_t c = 2; c < columns.size(); c += q) {
    const std::string& col = columns[c];
    const std::string tail = "_mass";
    if (col.size() <= tail.size() || col.compare(col.size() - tail.size(), tail.size(), tail) != 0)
      throw InputError(path + ": /series/multimaterial/budget: column '" + col + "' is not a material's mass");
    const std::string who = col.substr(0, col.size() - tail.size());
    if (who == "total") break;
    materials.push_back(who);
  }
  // Content and outflow, and in newer logs the walls: 2 or 3 groups of five per material
  // and the total.
  const std::size_t group = q * (materials.size() + 1);
  has_wall = columns.size() == 2 + 3 * group;
  rows.clear();
  for (std::size_t k = 0; k + columns.size() <= data.size(); k += columns.size())
    rows.emplace_back(data.begin() + std::ptrdiff_t(k), data.begin() + std::ptrdiff_t(k + columns.size()));
}

BudgetSeries read_budget_series(const std::vector<std::string>& checkpoints) {
  BudgetSeries out;
  std::vector<std::vector<double>> all;
  for (const auto& path : checkpoints) {
    Grid grid;
    read_checkpoint_header(path, &grid);
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
    bool has_wall = false;
    budget_log_of(path, names, rows, has_wall);
    if (out.materials.empty()) out.materials = names, out.has_wall = has_wall;
    if (names != out.materials) throw InputError(path + ": materials differ from the run's first checkpoint");
    if (has_wall != out.has_wall) throw InputError(path + ": budget log columns differ from the run's first checkpoint");
    out.axisymmetric = grid.axisymmetric();
    for (auto& r : rows) {
      if (r.size() != out.row_size())
        throw InputError(path + ": budget log row of " + std::to_string(r.size()) + " columns, expected " +
                         std::to_string(out.row_size()));
      all.push_back(std::move(r));
    }
  }
  // The last row of each cycle, in the order those rows were logged.
  std::map<double, std::size_t> last;
  for (std::size_t k = 0; k < all.size(); ++k) last[all[k][1]] = k;
  std::vector<std::size_t> keep;
  for (const auto& [cycle, k] : last) keep.push_back(k);
  std::sort(keep.begin(), keep.end());
  for (std::size_t k : keep) out.rows.push_back(std::move(all[k]));
  return out;
}

}  // namespace crater
