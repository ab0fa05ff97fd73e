#include "postprocess/multimaterial_fields.hpp"

#include <cstddef>
#include <limits>
#include <string>

#include "postprocess/material_quantities.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"

namespace crater {

VtiExtras multimaterial_fields(RunState& s) {
  VtiExtras out;
  auto model = multimaterial::multi_model(s);
  if (!model) return out;
  model->project(s, false);  // each material's level set at the vertices
  const auto& mats = model->materials();
  const Grid& g = s.grid();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Per material its quantities, and where its arrays start in out.point.
  std::vector<std::vector<MaterialQuantity>> quantities;
  std::vector<std::size_t> first, primitives;
  for (std::size_t m = 0; m < mats.size(); ++m) {
    const auto names = mats[m].physics->primitive_names();
    primitives.push_back(names.size());
    quantities.push_back(material_quantities(names, g.axisymmetric()));
    first.push_back(out.point.size());
    for (const auto& q : quantities.back()) out.point.push_back({mats[m].name + "." + q.name, {}, q.components});
    out.field.push_back({"material_index." + mats[m].name, {double(m)}, 1});
  }
  NamedValues owner{"material", {}, 1};

  std::vector<double> w, v(9);
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      const std::size_t node = g.node(i, j);
      int best = -1;
      double best_phi = 0.0;
      for (std::size_t m = 0; m < mats.size(); ++m)
        if (mats[m].phi[node] < best_phi) best = int(m), best_phi = mats[m].phi[node];
      owner.values.push_back(best);
      for (std::size_t m = 0; m < mats.size(); ++m) {
        const bool owns = int(m) == best;
        if (owns) {
          w.assign(primitives[m], 0.0);
          mats[m].solver->primitive_at_node(i, j, w.data());
        }
        for (std::size_t k = 0; k < quantities[m].size(); ++k) {
          const MaterialQuantity& q = quantities[m][k];
          v.assign(std::size_t(q.components), nan);
          if (owns) q.value(w.data(), v.data());
          auto& values = out.point[first[m] + k].values;
          values.insert(values.end(), v.begin(), v.end());
        }
      }
    }
  out.point.push_back(std::move(owner));
  return out;
}

}  // namespace crater
