#pragma once
// impact-1d metrics (crater-post --metrics impact-1d): a flyer body "flyer" strikes a
// target body "target" at rest, 1D strain along z in an r-z strip, against the exact
// impedance match of the scene (solve/multimaterial/impact_exact.hpp). Per level:
//   * at the plateau time (the checkpoint nearest 1.2 us): the interface (midway between
//     the flyer's lowest and the target's highest marker), the mean axial velocity, axial
//     stress and density on each side in windows clear of the interface and the waves
//     (target 0.3..3 mm below it, flyer 0.3..1.3 mm above it), and their errors;
//   * the separation: the first checkpoint where the gap between the fronts exceeds one
//     cell, the gap at the end and the flyer's mean velocity at the end;
//   * per material and in total, the largest and the final relative mass change.
#include <string>

#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/metrics/budget_series.hpp"
#include "postprocess/metrics/metric_list.hpp"
#include "postprocess/run_folder.hpp"

namespace crater {

// profile_csv: where to write the plateau-time profile ("" for none).
MetricList impact_1d_metrics(const RunFolder& run, const BudgetSeries& b, const std::string& profile_csv);
// summary "reference": the exact impedance match and where it comes from.
Json impact_1d_reference(const Scene& scene);
// The exact impedance match of the scene's bodies "flyer" and "target" (the JSON of
// crater-impact-exact).
Json impact_match_json(const Scene& scene);

}  // namespace crater
