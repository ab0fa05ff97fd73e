#pragma once
// What crater-post measures in a multimaterial run beyond the fronts' kinematic figures:
// the materials' budgets of every level (always), the cracks and fragments of its last
// checkpoint (always: metrics/cracks.hpp, metrics/fragments.hpp), and the figures of a metrics family that
// crater-post --metrics NAME asks for:
//   taylor   the Taylor cylinder (postprocess/metrics/taylor.hpp): per level the final
//            length, footprint, budgets and outline_<nx>x<ny>.csv; the convergence table
//            and the specimen as built (summary "initial").
//   impact-1d  a flyer on a target in a strip (postprocess/metrics/impact_1d.hpp): the
//            interface plateaus against the scene's exact impedance match, the separation,
//            the mass budgets; profile.csv of the finest level at the plateau time.
//   wilkins-free  the free-face Wilkins flyer plate (postprocess/metrics/wilkins_free.hpp):
//            wave speeds, plateaus, HEL, release arrival, the rear free-surface velocity
//            history; free_surface*.csv, profile.csv, xt.csv.
//   spall-1d  plate-impact spall with void growth (postprocess/metrics/spall_1d.hpp): the
//            spall plane, first failure, peak porosity, the rear free-surface velocity's
//            pull-back and spall strength, the peak tension; the convergence table.
//   plugging  a projectile through a plate (postprocess/metrics/plugging.hpp): the residual
//            velocity and its settling, the plug's separation, mass and velocity, the
//            outcome below the ballistic limit; projectile_<nx>x<ny>.csv per level.
// A --reference FILE.toml adds the comparison with measured figures (reference_file.hpp).
// Level by level, coarse to fine; finish() writes what spans the levels and the finest
// level's budget.csv.
#include <memory>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/metrics/budget_series.hpp"
#include "postprocess/metrics/convergence.hpp"
#include "postprocess/metrics/reference_file.hpp"
#include "postprocess/run_folder.hpp"

namespace crater {

struct MetricsRequest {
  std::string family;     // "" (budgets only) or one of metrics_families()
  std::string reference;  // "" or a reference TOML file
};

// The families --metrics knows, for the usage line and the option check.
const std::vector<std::string>& metrics_families();

class CaseMetrics {
 public:
  CaseMetrics(MetricsRequest request, std::string out);
  // Adds a multimaterial level's figures to its summary "metrics" object.
  void add_level(Json& metrics, const RunFolder& run, const RunState& final);
  // The figures over the levels (convergence, initial state, reference) into the summary,
  // and budget.csv of the last level added.
  void finish(Json& summary) const;

 private:
  MetricsRequest request_;
  std::string out_;
  CaseReference reference_;
  std::vector<LevelFigures> levels_;
  BudgetSeries finest_;
  Json initial_;
  Json case_reference_;  // what the family itself compares with
};

}  // namespace crater
