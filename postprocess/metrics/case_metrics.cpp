#include "postprocess/metrics/case_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "postprocess/metrics/conservation.hpp"
#include "postprocess/metrics/crater.hpp"
#include "postprocess/metrics/cracks.hpp"
#include "postprocess/metrics/fragments.hpp"
#include "postprocess/metrics/impact_1d.hpp"
#include "postprocess/metrics/materials_budget.hpp"
#include "postprocess/metrics/plugging.hpp"
#include "postprocess/metrics/spall_1d.hpp"
#include "postprocess/metrics/taylor.hpp"
#include "postprocess/metrics/wilkins_free.hpp"
#include "postprocess/metrics/wilkins_reference.hpp"

namespace crater {

namespace {

// Adds <figure>_error_pct for every reference number that names a figure of the level
// (nan: not known).
void compare_with_reference(MetricList& m, const CaseReference& r) {
  for (const auto& [key, value] : r.experiment)
    if (m.has(key) && std::isfinite(value) && value != 0.0) m.add(key + "_error_pct", 100 * (m.get(key) - value) / value);
}

}  // namespace

const std::vector<std::string>& metrics_families() {
  static const std::vector<std::string> f = {"taylor", "impact-1d", "wilkins-free", "spall-1d", "spall", "plugging"};
  return f;
}

CaseMetrics::CaseMetrics(MetricsRequest request, std::string out) : request_(std::move(request)), out_(std::move(out)) {
  const auto& f = metrics_families();
  if (!request_.family.empty() && std::find(f.begin(), f.end(), request_.family) == f.end()) {
    std::string known;
    for (const auto& n : f) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--metrics " + request_.family + ": unknown metrics family (known: " + known + ")");
  }
  if (!request_.reference.empty()) reference_ = read_case_reference(request_.reference);
}

void CaseMetrics::add_level(Json& metrics, const RunFolder& run, const RunState& final) {
  BudgetSeries b = read_budget_series(run.checkpoints);
  metrics["materials"] = materials_budget_json(b);
  metrics["materials_total"] = materials_total_json(b);
  metrics["boundary_outflow"] = boundary_outflow_json(b);
  if (b.has_wall) metrics["boundary_walls"] = boundary_walls_json(b);
  metrics["conservation"] = conservation_json(b);
  metrics["materials_geometry"] = materials_budget_geometry(b);
  metrics["cracks"] = cracks_json(final);
  metrics["fragments"] = fragments_json(final);
  const Grid& g = final.grid();
  LevelFigures lf;
  lf.cells = {g.cells[0], g.cells[1]};
  lf.h = g.h(0);
  if (request_.family == "taylor") {
    lf.figures = taylor_metrics(final, b);
    write_taylor_outline_csv(out_ + "/outline_" + cells_tag(g) + ".csv", final);
    initial_ = taylor_initial(final.scene);
  } else if (request_.family == "impact-1d") {
    lf.figures = impact_1d_metrics(run, b, out_ + "/profile.csv");  // the finest level's stays
    case_reference_ = impact_1d_reference(final.scene);
  } else if (request_.family == "wilkins-free") {
    lf.figures = wilkins_free_metrics(run, out_);  // the finest level's files stay
    case_reference_ = wilkins_free_reference(final.scene);
  } else if (request_.family == "spall-1d") {
    lf.figures = spall_1d_metrics(run, out_);
    case_reference_ = spall_1d_reference(final.scene);
  } else if (request_.family == "spall") {
    lf.figures = crater_metrics(final, out_ + "/crater_" + cells_tag(g) + ".csv");
  } else if (request_.family == "plugging") {
    lf.figures = plugging_metrics(run, b, out_);
  }
  compare_with_reference(lf.figures, reference_);
  lf.figures.into(metrics);
  levels_.push_back(std::move(lf));
  finest_ = std::move(b);
}

void CaseMetrics::finish(Json& summary) const {
  if (request_.family == "taylor") {
    summary["initial"] = initial_;
    summary["convergence"] = convergence_json(
        levels_, {"final_length_mm", "footprint_diameter_mm", "mass_change_end_pct", "energy_change_end_pct"});
  }
  if (request_.family == "spall-1d")
    summary["convergence"] = convergence_json(
        levels_, {"spall_plane_depth_mm", "first_failure_time_s", "peak_porosity", "free_surface_peak_m_s",
                  "pullback_m_s", "spall_strength_gpa", "peak_tension_sigma_zz_gpa"});
  if (request_.family == "spall")
    summary["convergence"] = convergence_json(
        levels_, {"crater_depth_mm", "crater_radius_mm", "lip_height_mm", "rear_bulge_mm", "spall_radius_mm",
                  "spall_layer_mm", "ligament_mm", "spall_opening_mm"});
  if (request_.family == "plugging")
    summary["convergence"] = convergence_json(
        levels_, {"residual_velocity_m_s", "plug_mass_g", "plug_velocity_m_s", "projectile_kinetic_loss_pct"});
  if (request_.family == "impact-1d" || request_.family == "wilkins-free" || request_.family == "spall-1d")
    summary["reference"] = case_reference_;
  for (const auto& [key, value] : reference_.top_level) summary[key] = value;
  if (!finest_.rows.empty()) write_budget_csv(out_ + "/budget.csv", finest_);
}

}  // namespace crater
