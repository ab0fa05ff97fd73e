#pragma once
// Taylor impact metrics (crater-post --metrics taylor): the specimen is the scene's first
// body, a cylinder standing on a wall at z = 0.
//   final_length_mm        highest marker of its front at the last checkpoint
//   footprint_diameter_mm  twice the largest radius of its markers on the wall (z < h/2)
//   kinetic_end_pct, rest_time_s (kinetic energy below 1 % of the initial), the mass,
//   energy and axial momentum changes: from the per-step budget rows (totals).
#include <string>

#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/metrics/budget_series.hpp"
#include "postprocess/metrics/metric_list.hpp"

namespace crater {

MetricList taylor_metrics(const RunState& final, const BudgetSeries& b);
// The deformed outline (its markers in link order), in mm: r_mm,z_mm.
void write_taylor_outline_csv(const std::string& path, const RunState& final);
// The specimen as built: length_mm, diameter_mm, speed_m_per_s.
Json taylor_initial(const Scene& scene);

}  // namespace crater
