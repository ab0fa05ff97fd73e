#include "postprocess/metrics/impact_1d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "postprocess/metrics/axial_column.hpp"
#include "solve/modes.hpp"
#include "solve/multimaterial/impact_exact.hpp"

namespace crater {

namespace {

constexpr double kPlateauTime = 1.2e-6;

const BodySpec& body_named(const Scene& scene, const std::string& name) {
  for (const auto& b : scene.bodies)
    if (b.name == name) return b;
  throw InputError(scene.path + ": --metrics impact-1d needs a body '" + name + "'");
}

multimaterial::ImpactMatch exact_match(const Scene& scene) {
  const BodySpec &f = body_named(scene, "flyer"), &t = body_named(scene, "target");
  const double V = std::hypot(f.velocity[0] - t.velocity[0], f.velocity[1] - t.velocity[1]);
  return multimaterial::impact_match(exact_material(scene, f.material), exact_material(scene, t.material), V);
}

void write_profile(const std::string& path, const AxialColumn& t, const AxialColumn& f, double zi,
                   const std::string& target_mat, const std::string& flyer_mat) {
  std::string text = "z,rho,u,p,sxx,sigma_xx,material\n";
  char buf[256];
  for (std::size_t k = 0; k < t.z.size(); ++k) {
    const bool below = t.z[k] <= zi;
    const AxialColumn& c = below ? t : f;
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", c.z[k], c.rho[k], c.v[k], c.p[k], c.szz[k],
                  c.sigma[k], (below ? target_mat : flyer_mat).c_str());
    text += buf;
  }
  write_text_atomic(path, text);
}

}  // namespace

Json impact_match_json(const Scene& scene) {
  Json exact = exact_match(scene).json();
  const BodySpec &f = body_named(scene, "flyer"), &t = body_named(scene, "target");
  exact["flyer_speed"] = std::hypot(f.velocity[0] - t.velocity[0], f.velocity[1] - t.velocity[1]);
  return exact;
}

Json impact_1d_reference(const Scene& scene) {
  Json j = Json::object();
  j["exact"] = impact_match_json(scene);
  j["source"] =
      "crater-post from the scene (as crater-impact-exact): impedance match of the two-wave (elastic precursor + "
      "plastic shock) Hugoniots of both perfectly plastic Mie-Gruneisen solids (solve/multimaterial/impact_exact.cpp, "
      "solve/exact/ep_piston.cpp)";
  j["velocity_sign"] = "flyer moves along -z: the exact interface velocity is -interface_velocity";
  return j;
}

MetricList impact_1d_metrics(const RunFolder& run, const BudgetSeries& b, const std::string& profile_csv) {
  std::vector<RunState> states;
  for (const auto& p : run.checkpoints) states.push_back(load_run_state(p, attach_mode));
  const Scene& scene = states.front().scene;
  const std::string flyer_mat = body_named(scene, "flyer").material, target_mat = body_named(scene, "target").material;
  const auto ex = exact_match(scene);
  const exact::EpMaterial eos_t = exact_material(scene, target_mat), eos_f = exact_material(scene, flyer_mat);
  std::size_t k = 0;
  for (std::size_t c = 1; c < states.size(); ++c)
    if (std::fabs(states[c].header.time - kPlateauTime) < std::fabs(states[k].header.time - kPlateauTime)) k = c;
  double fz0, fz1, tz0, tz1;
  body_extent_z(states[k], "flyer", fz0, fz1);
  body_extent_z(states[k], "target", tz0, tz1);
  const double zi = 0.5 * (fz0 + tz1);
  const AxialColumn t = axial_column(states[k], target_mat, eos_t), f = axial_column(states[k], flyer_mat, eos_f);
  const double h = t.z[1] - t.z[0];
  std::vector<char> wt(t.z.size()), wf(f.z.size());
  for (std::size_t j = 0; j < t.z.size(); ++j) wt[j] = t.z[j] > zi - 3e-3 && t.z[j] < zi - 3e-4;
  for (std::size_t j = 0; j < f.z.size(); ++j) wf[j] = f.z[j] > zi + 3e-4 && f.z[j] < zi + 1.3e-3;
  const double u_ex = -ex.u, s_ex = ex.sigma;  // the flyer moves along -z
  MetricList m;
  m.add("plateau_time_s", states[k].header.time);
  m.add("interface_z_m", zi);
  const double tv = masked_mean(t.v, wt), fv = masked_mean(f.v, wf), ts = masked_mean(t.sigma, wt),
               fs = masked_mean(f.sigma, wf), tr = masked_mean(t.rho, wt), fr = masked_mean(f.rho, wf);
  m.add("target_velocity", tv);
  m.add("flyer_velocity", fv);
  m.add("target_sigma_zz", ts);
  m.add("flyer_sigma_zz", fs);
  m.add("target_rho", tr);
  m.add("flyer_rho", fr);
  const std::vector<std::pair<const char*, double>> errors = {
      {"target_velocity_error_pct", 100 * (tv - u_ex) / std::fabs(u_ex)},
      {"flyer_velocity_error_pct", 100 * (fv - u_ex) / std::fabs(u_ex)},
      {"target_sigma_error_pct", 100 * (ts - s_ex) / std::fabs(s_ex)},
      {"flyer_sigma_error_pct", 100 * (fs - s_ex) / std::fabs(s_ex)},
      {"target_rho_error_pct", 100 * (tr - ex.rho_target) / ex.rho_target},
      {"flyer_rho_error_pct", 100 * (fr - ex.rho_flyer) / ex.rho_flyer}};
  double worst = 0.0;
  for (const auto& [key, v] : errors) m.add(key, v), worst = std::max(worst, std::fabs(v));
  m.add("plateau_error_max_pct", worst);
  // Separation: the first checkpoint with a gap above one cell.
  double t_sep = -1.0, gap_end = 0.0;
  bool separated = false;
  for (const auto& s : states) {
    double a0, a1, b0, b1;
    body_extent_z(s, "flyer", a0, a1);
    body_extent_z(s, "target", b0, b1);
    const double gap = a0 - b1;
    if (!separated && gap > h) separated = true, t_sep = s.header.time;
    gap_end = gap;
  }
  m.add("separation_time_s", t_sep);
  m.add_flag("separated", separated);
  m.add("gap_at_end_m", gap_end);
  // The flyer's mean velocity at the end, over its inside (two cells clear of its faces).
  const RunState& last = states.back();
  const AxialColumn f2 = axial_column(last, flyer_mat, eos_f);
  double l0, l1;
  body_extent_z(last, "flyer", l0, l1);
  const std::size_t n = f2.v.size();
  const double stop = t.z.back(), step = stop / double(n - 1);  // z from 0 to the top, as linspace
  std::vector<char> inside(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double zz = j + 1 == n ? stop : double(j) * step;
    inside[j] = zz > l0 + 2 * h && zz < l1 - 2 * h;
  }
  m.add("flyer_final_mean_velocity", masked_mean(f2.v, inside));
  m.add("end_time_s", last.header.time);
  // Budgets: per material (the model's order) and the total.
  for (std::size_t q = 0; q <= b.materials.size(); ++q) {
    const std::string who = q < b.materials.size() ? b.materials[q] : "total";
    const double m0 = b.at(0, q, BudgetSeries::mass);
    double worst_m = 0.0;
    for (std::size_t r = 0; r < b.rows.size(); ++r) worst_m = std::max(worst_m, std::fabs(b.at(r, q, BudgetSeries::mass) / m0 - 1));
    m.add(who + "_mass_change_max_rel", worst_m);
    m.add(who + "_mass_change_end_rel", b.at(b.rows.size() - 1, q, BudgetSeries::mass) / m0 - 1);
  }
  m.add("total_energy_change_end_rel",
        b.at(b.rows.size() - 1, b.total(), BudgetSeries::energy) / b.at(0, b.total(), BudgetSeries::energy) - 1);
  m.add_count("budget_rows", (long long)b.rows.size());
  if (!profile_csv.empty()) write_profile(profile_csv, t, f, zi, target_mat, flyer_mat);
  return m;
}

}  // namespace crater
