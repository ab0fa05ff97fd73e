#include "postprocess/metrics/convergence.hpp"

#include <cmath>
#include <tuple>

namespace crater {

Json convergence_json(const std::vector<LevelFigures>& levels, const std::vector<std::string>& keys) {
  const std::size_t n = levels.size();
  // The last triple (in order i < j < k) with h_i / h_j = h_j / h_k.
  bool found = false;
  std::size_t ti = 0, tj = 0, tk = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const double r1 = levels[i].h / levels[j].h, r2 = levels[j].h / levels[k].h;
        if (std::fabs(r1 - r2) < 1e-9 * r1) found = true, ti = i, tj = j, tk = k;
      }
  Json out = Json::object();
  for (const auto& q : keys) {
    std::vector<double> v;
    for (const auto& l : levels) v.push_back(l.figures.get(q));
    std::vector<double> d;
    for (std::size_t k = 1; k < v.size(); ++k) d.push_back(v[k] - v[k - 1]);
    Json c = Json::object();
    c["values"] = v;
    c["successive_differences"] = d;
    if (found) {
      c["order_levels"] = std::vector<std::vector<int>>{{levels[ti].cells[0], levels[ti].cells[1]},
                                                        {levels[tj].cells[0], levels[tj].cells[1]},
                                                        {levels[tk].cells[0], levels[tk].cells[1]}};
      const double d1 = v[tj] - v[ti], d2 = v[tk] - v[tj];
      // An order only where the differences shrink monotonically; growing differences
      // (not yet in the asymptotic range) are flagged instead.
      const bool contracting = d2 != 0 && d1 * d2 > 0 && std::fabs(d2) < std::fabs(d1);
      c["observed_order"] = contracting ? Json(std::log(std::fabs(d1 / d2)) / std::log(levels[ti].h / levels[tj].h)) : Json();
      c["differences_grow"] = std::fabs(d2) >= std::fabs(d1);
    }
    out[q] = c;
  }
  return out;
}

}  // namespace crater
