#include "postprocess/metrics/materials_budget.hpp"

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "postprocess/metrics/conservation.hpp"

namespace crater {

namespace {

struct Figure {
  const char* key;
  BudgetSeries::Quantity q;
};
// The summary's figures; the radial momentum is left out (its vector sum over a body of
// revolution vanishes).
constexpr Figure kFigures[] = {{"mass_kg", BudgetSeries::mass},
                               {"momentum_z_kg_m_s", BudgetSeries::momentum_y},
                               {"energy_j", BudgetSeries::energy},
                               {"kinetic_j", BudgetSeries::kinetic}};

Json figures_json(const BudgetSeries& b, std::size_t m) {
  const double f = whole_body_factor(b);
  Json j = Json::object(), initial = Json::object(), change = Json::object();
  const std::size_t last = b.rows.size() - 1;
  for (const auto& fig : kFigures) {
    const double v0 = f * b.at(0, m, fig.q), v1 = f * b.at(last, m, fig.q);
    j[fig.key] = v1;
    initial[fig.key] = v0;
    // Relative to the initial magnitude; null where it starts at zero (a body at rest).
    change[fig.key] = v0 != 0.0 ? Json((v1 - v0) / std::fabs(v0)) : Json();
  }
  j["initial"] = initial;
  j["change_rel"] = change;
  return j;
}

Json outflow_json(const BudgetSeries& b, std::size_t m) {
  const double f = whole_body_factor(b);
  Json j = Json::object();
  for (const auto& fig : kFigures) j[fig.key] = f * b.outflow(b.rows.size() - 1, m, fig.q);
  return j;
}

Json wall_json(const BudgetSeries& b, std::size_t m) {
  const double f = whole_body_factor(b);
  Json j = Json::object();
  for (const auto& fig : kFigures) j[fig.key] = f * b.wall(b.rows.size() - 1, m, fig.q);
  return j;
}

// The conservation residual (content + outflow + wall - initial content) / |initial
// content| of the conserved figures; the energy only for the total (the materials
// exchange energy at their contacts).
Json residual_json(const BudgetSeries& b, std::size_t m) {
  Json j = Json::object();
  const std::size_t last = b.rows.size() - 1;
  for (const auto& fig : kFigures) {
    if (fig.q == BudgetSeries::kinetic || fig.q == BudgetSeries::momentum_y) continue;
    if (fig.q == BudgetSeries::energy && m != b.total()) continue;
    const double v0 = b.at(0, m, fig.q), v1 = b.at(last, m, fig.q);
    const double out = b.outflow(last, m, fig.q) + b.wall(last, m, fig.q);
    j[fig.key] = v0 != 0.0 ? Json((v1 + out - v0) / std::fabs(v0)) : Json();
  }
  return j;
}

void need_rows(const BudgetSeries& b) {
  if (b.rows.empty()) throw InputError("the run's checkpoints hold no budget rows");
}

}  // namespace

double whole_body_factor(const BudgetSeries& b) { return b.axisymmetric ? 2.0 * M_PI : 1.0; }

std::string materials_budget_geometry(const BudgetSeries& b) {
  return b.axisymmetric ? "axisymmetric: whole bodies, integrals over 2 pi r dr dz"
                        : "planar: per metre of depth, integrals over dx dy";
}

Json materials_budget_json(const BudgetSeries& b) {
  need_rows(b);
  Json j = Json::object();
  for (std::size_t m = 0; m < b.materials.size(); ++m) {
    j[b.materials[m]] = figures_json(b, m);
    j[b.materials[m]]["residual_rel"] = residual_json(b, m);
  }
  return j;
}

Json materials_total_json(const BudgetSeries& b) {
  need_rows(b);
  Json j = figures_json(b, b.total());
  j["residual_rel"] = residual_json(b, b.total());
  return j;
}

Json boundary_outflow_json(const BudgetSeries& b) {
  need_rows(b);
  Json j = Json::object();
  for (std::size_t m = 0; m < b.materials.size(); ++m) j[b.materials[m]] = outflow_json(b, m);
  j["total"] = outflow_json(b, b.total());
  return j;
}

Json boundary_walls_json(const BudgetSeries& b) {
  need_rows(b);
  Json j = Json::object();
  for (std::size_t m = 0; m < b.materials.size(); ++m) j[b.materials[m]] = wall_json(b, m);
  j["total"] = wall_json(b, b.total());
  return j;
}

void write_budget_csv(const std::string& path, const BudgetSeries& b) {
  const double f = whole_body_factor(b);
  const char* radial = b.axisymmetric ? "momentum_r_kg_m_s" : "momentum_x_kg_m_s";
  const char* names[BudgetSeries::kQuantities] = {"mass_kg", radial, "momentum_z_kg_m_s", "energy_j", "kinetic_j"};
  std::string text = "time_s,cycle";
  std::vector<const char*> prefixes = {"", "outflow_"};
  if (b.has_wall) prefixes.push_back("wall_");
  for (const char* prefix : prefixes)
    for (std::size_t m = 0; m <= b.materials.size(); ++m)
      for (const char* n : names)
        text += "," + (m < b.materials.size() ? b.materials[m] : std::string("total")) + "_" + prefix + n;
  const std::vector<ConservationFigure>& figs = conservation_figures(b);
  for (const auto& fig : figs) text += std::string(",error_") + fig.key;
  text += "\n";
  char buf[40];
  for (std::size_t k = 0; k < b.rows.size(); ++k) {
    const auto& r = b.rows[k];
    std::snprintf(buf, sizeof buf, "%.17g,%.0f", r[0], r[1]);
    text += buf;
    for (std::size_t c = 2; c < r.size(); ++c) {
      std::snprintf(buf, sizeof buf, ",%.17g", f * r[c]);
      text += buf;
    }
    for (const auto& fig : figs) {
      std::snprintf(buf, sizeof buf, ",%.9g", conservation_error_pct(b, k, b.total(), fig));
      text += buf;
    }
    text += "\n";
  }
  write_text_atomic(path, text);
}

}  // namespace crater
