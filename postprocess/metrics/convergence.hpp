#pragma once
// Convergence of level figures: the values and successive differences over the levels
// (coarse to fine), and the observed order from the finest three levels whose spacings
// stand in a constant ratio (e.g. 40, 80, 160 cells), where the differences contract.
#include <array>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "postprocess/metrics/metric_list.hpp"

namespace crater {

struct LevelFigures {
  std::array<int, 2> cells{0, 0};
  double h = 0;
  MetricList figures;
};

Json convergence_json(const std::vector<LevelFigures>& levels, const std::vector<std::string>& keys);

}  // namespace crater
