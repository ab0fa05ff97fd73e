#include "postprocess/metrics/budget_series.hpp"

#include <algorithm>
#include <map>

#include "core/errors.hpp"
#include "solve/modes.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"

namespace crater {

void budget_log_of(const RunState& s, std::vector<std::string>& materials, std::vector<std::vector<double>>& rows) {
  auto model = multimaterial::multi_model(s);
  if (!model) throw InputError(s.scene.path + ": not a multimaterial run (no budget log)");
  materials.clear();
  for (const auto& m : model->materials()) materials.push_back(m.name);
  rows = model->log().rows();
}

BudgetSeries read_budget_series(const std::vector<std::string>& checkpoints) {
  BudgetSeries out;
  std::vector<std::vector<double>> all;
  for (const auto& path : checkpoints) {
    RunState s = load_run_state(path, attach_mode);
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
    budget_log_of(s, names, rows);
    if (out.materials.empty()) out.materials = names;
    if (names != out.materials) throw InputError(path + ": materials differ from the run's first checkpoint");
    out.axisymmetric = s.grid().axisymmetric();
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
