#pragma once
// crater-post's metric families, by the names solve/modes.hpp's table gives each mode
// (Mode::post): what every run of a mode gets, level by level.
//   fronts     the bodies' fronts against their exact shapes (kinematic_metrics.hpp):
//              metrics.<body>, history.csv rows per body and checkpoint
//   hydro      the flow's totals and extremes (hydro_metrics.hpp): metrics, history.csv
//              rows per checkpoint, the primitives in the .vti files, profile.csv
//   materials  the materials' budgets and, with --metrics NAME, a case's figures
//              (metrics/case_metrics.hpp); the per-material fields in the .vti files
// A run's families are made once for its post-processing (they gather figures over the
// levels, coarse to fine).
#include <memory>
#include <ostream>
#include <string>

#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/metrics/case_metrics.hpp"
#include "postprocess/run_folder.hpp"
#include "postprocess/vtk_export.hpp"

namespace crater {

class ModeMetrics {
 public:
  virtual ~ModeMetrics() = default;
  // The .vti arrays beyond the checkpoint's own fields; false where the family has none.
  virtual bool vtk_fields(RunState& /*s*/, VtiExtras& /*out*/) const { return false; }
  // history.csv: the header ("" where the family writes none) and a checkpoint's rows.
  virtual std::string history_header() const { return ""; }
  virtual void history_rows(const RunState& /*s*/, const RunState& /*first*/, std::ostream& /*out*/) const {}
  // A level's figures into its summary "metrics" object; first: the run's first checkpoint.
  virtual void level(Json& metrics, const RunFolder& run, const RunState& last, const RunState& first) = 0;
  // The tail of the level's progress line ("" for none).
  virtual std::string level_line(const RunState& /*last*/, const RunState& /*first*/) const { return ""; }
  // The same from the level's metrics once every family has added its own.
  virtual std::string level_metrics_line(const Json& /*metrics*/) const { return ""; }
  // After the last level: what spans the levels into the summary, the finest level's files.
  virtual void finish(Json& /*summary*/, const RunState& /*finest*/) const {}
};

// The family of that name for a run posted to `out`. Throws RunError for a name the
// table of modes uses but crater-post lacks (unit.Modes checks there is none).
std::unique_ptr<ModeMetrics> make_mode_metrics(const std::string& family, const MetricsRequest& request,
                                               const std::string& out);
// Whether crater-post has the family (for the test of the table).
bool has_mode_metrics(const std::string& family);

}  // namespace crater
