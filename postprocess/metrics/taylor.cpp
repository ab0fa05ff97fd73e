#include "postprocess/metrics/taylor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"

namespace crater {

namespace {

const BodySpec& specimen(const Scene& scene) {
  if (scene.bodies.empty()) throw InputError(scene.path + ": --metrics taylor: the scene has no body");
  return scene.bodies.front();
}

const Front& specimen_front(const RunState& s) {
  const std::string& body = specimen(s.scene).name;
  for (const auto& f : s.fronts)
    if (f.body == body && f.size() > 0) return f;
  throw InputError(s.scene.path + ": --metrics taylor: body '" + body + "' has no front");
}

}  // namespace

MetricList taylor_metrics(const RunState& final, const BudgetSeries& b) {
  const Front& f = specimen_front(final);
  const double h = final.grid().h(0);
  MetricList m;
  const double top = *std::max_element(f.y.begin(), f.y.end());
  double wall_r = -std::numeric_limits<double>::infinity();
  bool on_wall = false;
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f.y[k] < 0.5 * h) wall_r = std::max(wall_r, f.x[k]), on_wall = true;
  m.add("final_length_mm", top * 1e3);
  m.add("footprint_diameter_mm", on_wall ? 2e3 * wall_r : std::numeric_limits<double>::quiet_NaN());
  m.add("end_time_s", final.header.time);
  m.add_count("markers", (long long)f.size());
  if (b.rows.empty()) throw InputError(final.scene.path + ": --metrics taylor: no budget rows");
  const std::size_t t = b.total(), last = b.rows.size() - 1;
  const double m0 = b.at(0, t, BudgetSeries::mass);
  double dm_max = 0.0;
  for (std::size_t r = 0; r < b.rows.size(); ++r) dm_max = std::max(dm_max, std::fabs(b.at(r, t, BudgetSeries::mass) / m0 - 1));
  m.add("mass_change_end_pct", 100 * (b.at(last, t, BudgetSeries::mass) / m0 - 1));
  m.add("mass_change_max_pct", 100 * dm_max);
  m.add("energy_change_end_pct", 100 * (b.at(last, t, BudgetSeries::energy) / b.at(0, t, BudgetSeries::energy) - 1));
  const double ke0 = b.at(0, t, BudgetSeries::kinetic);
  m.add("kinetic_end_pct", 100 * b.at(last, t, BudgetSeries::kinetic) / ke0);
  double rest = -1.0;
  for (std::size_t r = 0; r < b.rows.size(); ++r)
    if (b.at(r, t, BudgetSeries::kinetic) < 0.01 * ke0) { rest = b.rows[r][0]; break; }
  m.add("rest_time_s", rest);
  m.add("axial_momentum_end_pct", 100 * b.at(last, t, BudgetSeries::momentum_y) / b.at(0, t, BudgetSeries::momentum_y));
  m.add_count("budget_rows", (long long)b.rows.size());
  return m;
}

void write_taylor_outline_csv(const std::string& path, const RunState& final) {
  const Front& f = specimen_front(final);
  std::string text = "r_mm,z_mm\n";
  char buf[64];
  for (std::size_t k = 0; k < f.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f\n", f.x[k] * 1e3, f.y[k] * 1e3);
    text += buf;
  }
  write_text_atomic(path, text);
}

Json taylor_initial(const Scene& scene) {
  const BodySpec& b = specimen(scene);
  if (b.shape != "cylinder") throw InputError(scene.path + ": --metrics taylor: body '" + b.name + "' is not a cylinder");
  Json j = Json::object();
  j["length_mm"] = b.length * 1e3;
  j["diameter_mm"] = 2 * b.radius * 1e3;
  j["speed_m_per_s"] = std::fabs(b.velocity[1]);
  return j;
}

}  // namespace crater
