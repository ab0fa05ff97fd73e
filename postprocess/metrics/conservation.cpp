#include "postprocess/metrics/conservation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "postprocess/metrics/materials_budget.hpp"

namespace crater {

namespace {

// Mass and energy: the initial content. Momentum: the largest the materials hold during
// the run (in planar runs, of the vector, so that a component that starts and stays near
// zero is measured against the motion there is).
double scale_of(const BudgetSeries& b, std::size_t m, BudgetSeries::Quantity q) {
  if (q == BudgetSeries::mass || q == BudgetSeries::energy) return std::fabs(b.at(0, m, q));
  double s = 0;
  for (std::size_t k = 0; k < b.rows.size(); ++k) {
    const double py = b.at(k, m, BudgetSeries::momentum_y);
    s = std::max(s, b.axisymmetric ? std::fabs(py) : std::hypot(b.at(k, m, BudgetSeries::momentum_x), py));
  }
  return s;
}

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(); }

}  // namespace

const std::vector<ConservationFigure>& conservation_figures(const BudgetSeries& b) {
  static const std::vector<ConservationFigure> rz = {
      {"mass_pct", BudgetSeries::mass}, {"energy_pct", BudgetSeries::energy}, {"momentum_z_pct", BudgetSeries::momentum_y}};
  static const std::vector<ConservationFigure> planar = {{"mass_pct", BudgetSeries::mass},
                                                         {"energy_pct", BudgetSeries::energy},
                                                         {"momentum_z_pct", BudgetSeries::momentum_y},
                                                         {"momentum_x_pct", BudgetSeries::momentum_x}};
  return b.axisymmetric ? rz : planar;
}

double conservation_error_pct(const BudgetSeries& b, std::size_t row, std::size_t m, const ConservationFigure& f) {
  const double scale = scale_of(b, m, f.q);
  if (!(scale > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double now = b.at(row, m, f.q) + b.outflow(row, m, f.q) + b.wall(row, m, f.q);
  return 100.0 * (now - b.at(0, m, f.q)) / scale;
}

Json conservation_json(const BudgetSeries& b) {
  Json j = Json::object();
  if (b.rows.empty()) return j;
  const std::size_t last = b.rows.size() - 1;
  for (const auto& f : conservation_figures(b)) {
    double worst = 0;
    for (std::size_t k = 0; k < b.rows.size(); ++k) {
      const double e = conservation_error_pct(b, k, b.total(), f);
      if (std::isnan(e) || std::fabs(e) > std::fabs(worst)) worst = e;
      if (std::isnan(e)) break;
    }
    j[f.key] = number_or_null(conservation_error_pct(b, last, b.total(), f));
    j[std::string(f.key) + "_max_abs"] = number_or_null(std::fabs(worst));
  }
  j["momentum_scale_kg_m_s"] = whole_body_factor(b) * scale_of(b, b.total(), BudgetSeries::momentum_y);
  j["walls_counted"] = b.has_wall;
  Json per = Json::object();
  const ConservationFigure mass = conservation_figures(b)[0];
  for (std::size_t m = 0; m < b.materials.size(); ++m) {
    Json one = Json::object();
    one["mass_pct"] = number_or_null(conservation_error_pct(b, last, m, mass));
    per[b.materials[m]] = one;
  }
  j["materials"] = per;
  return j;
}

}  // namespace crater
