#include "postprocess/metrics/wilkins_free.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "postprocess/metrics/axial_column.hpp"
#include "postprocess/metrics/wilkins_reference.hpp"
#include "postprocess/metrics/numpy_like.hpp"
#include "solve/modes.hpp"

namespace crater {

namespace {

constexpr double kT1 = 0.6e-6, kT2 = 1.2e-6;  // both before the precursor reaches the rear face
constexpr double kReleaseDrop = 0.01;        // arrival: |v| 1 % of the plateau below it
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// One checkpoint: both plates' axial profiles and the fronts' extents.
struct Snapshot {
  double t = 0, h = 0;
  std::vector<double> z;
  AxialColumn target, flyer;
  double rear = 0, top = 0, flyer_low = 0, flyer_back = 0;
};

// First z where a crosses level (from below), linearly interpolated; NaN if none.
double crossing(const std::vector<double>& z, const std::vector<double>& a, double level) {
  for (std::size_t k = 0; k + 1 < a.size(); ++k)
    if ((a[k + 1] > level) != (a[k] > level)) return z[k] + (level - a[k]) * (z[k + 1] - z[k]) / (a[k + 1] - a[k]);
  return kNaN;
}

struct Waves {
  double ze = 0, zp = 0;
  double u[2], sigma[2], rho[2], p[2];
  long cells[2];
};

// Fronts and plateaus (0: precursor, 1: behind the shock) of the target at one snapshot.
Waves waves(const Snapshot& sn, const exact::EpPiston& ex) {
  const auto& z = sn.z;
  const double h = sn.h;
  const auto& T = sn.target;
  std::vector<char> inside(z.size());
  std::vector<double> zi, a;
  for (std::size_t k = 0; k < z.size(); ++k) {
    inside[k] = z[k] > sn.rear + 2 * h && z[k] < sn.top - 2 * h;
    if (inside[k]) zi.push_back(z[k]), a.push_back(-T.v[k]);
  }
  const double u1 = ex.middle().u, u2 = ex.behind().u;
  Waves w;
  w.ze = crossing(zi, a, 0.5 * u1);
  w.zp = crossing(zi, a, 0.5 * (u1 + u2));
  std::vector<char> sel[2] = {std::vector<char>(z.size()), std::vector<char>(z.size())};
  for (std::size_t k = 0; k < z.size(); ++k) {
    sel[0][k] = inside[k] && z[k] > w.ze + 0.25 * (w.zp - w.ze) && z[k] < w.zp - 0.25 * (w.zp - w.ze);
    sel[1][k] = inside[k] && z[k] > w.zp + 0.25 * (sn.top - w.zp) && z[k] < sn.top - 0.25 * (sn.top - w.zp);
  }
  std::vector<double> speed(T.v.size());
  for (std::size_t k = 0; k < speed.size(); ++k) speed[k] = -T.v[k];
  for (int q = 0; q < 2; ++q) {
    w.u[q] = masked_mean(speed, sel[q]);
    w.sigma[q] = masked_mean(T.sigma, sel[q]);
    w.rho[q] = masked_mean(T.rho, sel[q]);
    w.p[q] = masked_mean(T.p, sel[q]);
    w.cells[q] = long(std::count(sel[q].begin(), sel[q].end(), 1));
  }
  return w;
}

// The first time after `after` that hist, once at or above (1 - drop) plateau, falls
// below it (linear between checkpoints); NaN if it never does.
double release_time(const std::vector<double>& times, const std::vector<double>& hist, double after, double plateau) {
  const double lvl = (1 - kReleaseDrop) * plateau;
  std::size_t k0 = times.size();
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] > after && hist[k] >= lvl) { k0 = k; break; }
  for (std::size_t k = k0; k < times.size(); ++k)
    if (hist[k] < lvl) {
      const double a = hist[k - 1], b = hist[k];
      return times[k - 1] + (a - lvl) / (a - b) * (times[k] - times[k - 1]);
    }
  return kNaN;
}

}  // namespace

MetricList wilkins_free_metrics(const RunFolder& run, const std::string& out_dir) {
  std::vector<Snapshot> snaps;
  Scene scene;
  for (const auto& path : run.checkpoints) {
    RunState s = load_run_state(path, attach_mode);
    if (snaps.empty()) scene = s.scene;
    const std::string tm = wilkins_body(s.scene, "target").material, fm = wilkins_body(s.scene, "flyer").material;
    Snapshot sn;
    sn.t = s.header.time;
    sn.target = axial_column(s, tm, exact_material(s.scene, tm));
    sn.flyer = axial_column(s, fm, exact_material(s.scene, fm));
    sn.z = sn.target.z;
    sn.h = s.grid().h(1);
    body_extent_z(s, "target", sn.rear, sn.top);
    body_extent_z(s, "flyer", sn.flyer_low, sn.flyer_back);
    snaps.push_back(std::move(sn));
  }
  const WilkinsExact ex = wilkins_exact(scene);
  const ReleaseHead rel = release_head(ex);
  const auto &P = ex.piston;
  const double rho0 = ex.mat.rho0, h = snaps[0].h;
  const std::size_t n = snaps.size();
  std::vector<double> times(n);
  for (std::size_t k = 0; k < n; ++k) times[k] = snaps[k].t;
  auto nearest = [&](double t) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < n; ++k)
      if (std::fabs(times[k] - t) < std::fabs(times[best] - t)) best = k;
    return best;
  };
  const std::size_t k1 = nearest(kT1), k2 = nearest(kT2);
  const Waves w1 = waves(snaps[k1], P), w2 = waves(snaps[k2], P);
  const double dt = times[k2] - times[k1];
  MetricList m;
  m.add("t1_s", times[k1]);
  m.add("t2_s", times[k2]);
  const double se = -(w2.ze - w1.ze) / dt, sp = -(w2.zp - w1.zp) / dt;
  m.add("elastic_speed_m_per_s", se);
  m.add("plastic_speed_m_per_s", sp);
  m.add("elastic_speed_error_pct", 100 * (se / P.precursor_speed() - 1));
  m.add("plastic_speed_error_pct", 100 * (sp / P.plastic_speed() - 1));
  const double z_imp = snaps[0].top;
  m.add("elastic_front_error_cells_t2", (w2.ze - (z_imp - P.precursor_speed() * times[k2])) / h);
  m.add("plastic_front_error_cells_t2", (w2.zp - (z_imp - P.plastic_speed() * times[k2])) / h);
  double worst = 0.0;
  const char* tags[2] = {"precursor", "behind"};
  const exact::EpState* states[2] = {&P.middle(), &P.behind()};
  for (int q = 0; q < 2; ++q) {
    const std::string t = tags[q];
    const exact::EpState& e = *states[q];
    const double err_u = 100 * (w2.u[q] - e.u) / std::fabs(e.u);
    const double err_s = 100 * (w2.sigma[q] - e.sigma_xx()) / std::fabs(e.sigma_xx());
    const double err_r = 100 * (w2.rho[q] - e.rho) / std::fabs(e.rho - rho0);
    m.add(t + "_u", w2.u[q]);
    m.add(t + "_u_error_pct", err_u);
    m.add(t + "_sigma_zz", w2.sigma[q]);
    m.add(t + "_sigma_zz_error_pct", err_s);
    m.add(t + "_rho", w2.rho[q]);
    m.add(t + "_rho_error_pct", err_r);
    worst = std::max({worst, std::fabs(err_u), std::fabs(err_s), std::fabs(err_r)});
  }
  m.add("hel_sigma_zz", w2.sigma[0]);
  m.add("hel_sigma_zz_exact", P.middle().sigma_xx());
  m.add("hel_error_pct", m.get("precursor_sigma_zz_error_pct"));
  m.add("plateau_error_max_pct", worst);
  // Histories: the interface velocity (target, two cells below the interface), a
  // Lagrangian station moving with the material, the rear free surface.
  const double u2 = P.behind().u;
  std::vector<double> v_if, v_st, rear;
  double zs = z_imp - kWilkinsStationDepth;
  for (std::size_t k = 0; k < n; ++k) {
    const Snapshot& sn = snaps[k];
    v_if.push_back(-interp(sn.top - 2 * h, sn.z, sn.target.v));
    v_st.push_back(-interp(zs, sn.z, sn.target.v));
    if (k + 1 < n) zs += interp(zs, sn.z, sn.target.v) * (times[k + 1] - times[k]);
    rear.push_back(sn.rear);
  }
  std::vector<double> v_fs = gradient(rear, times);
  for (double& v : v_fs) v = -v;
  // The checkpoints are too far apart in time for an arrival: the head is located in
  // space in every checkpoint after it entered the target (the first point below the
  // interface where |v| is 1 % under the plateau), its depth made Lagrangian (times
  // rho/rho0 of the shocked state), and a line depth = c (t - t_a) fitted.
  const double lvl = (1 - kReleaseDrop) * u2;
  std::vector<double> ts, ds;
  for (std::size_t k = 0; k < n; ++k) {
    const Snapshot& sn = snaps[k];
    std::vector<double> zb, vb;
    for (std::size_t j = sn.z.size(); j-- > 0;)  // from the interface down
      if (sn.z[j] < sn.top - 2 * h && sn.z[j] > sn.rear + 2 * h) zb.push_back(sn.z[j]), vb.push_back(-sn.target.v[j]);
    if (vb.size() < 3 || vb[0] >= lvl) continue;
    std::size_t j = 0;
    while (j < vb.size() && !(vb[j] >= lvl)) ++j;
    if (j == vb.size()) continue;
    const double zh = j > 0 ? zb[j - 1] + (lvl - vb[j - 1]) * (zb[j] - zb[j - 1]) / (vb[j] - vb[j - 1]) : zb[0];
    const double dl = (sn.top - zh) * P.behind().rho / rho0;
    // Only while the head runs through the shocked state of the target, clear of the
    // interface's first cells and of the rear face's reflection.
    if (0.5e-3 < dl && dl < 6e-3 && times[k] < 2.2e-6) ts.push_back(times[k]), ds.push_back(dl);
  }
  double t_if = kNaN, t_st = kNaN;
  if (ts.size() >= 3) {
    double tm = 0, dm = 0;
    for (std::size_t k = 0; k < ts.size(); ++k) tm += ts[k], dm += ds[k];
    tm /= double(ts.size()), dm /= double(ts.size());
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < ts.size(); ++k) sxy += (ts[k] - tm) * (ds[k] - dm), sxx += (ts[k] - tm) * (ts[k] - tm);
    const double c = sxy / sxx, d0 = dm - c * tm;
    m.add("release_head_speed_lagrangian_m_per_s", c);
    m.add("release_head_speed_exact_m_per_s", rel.c2);
    m.add_count("release_head_fit_points", (long long)ts.size());
    t_if = -d0 / c, t_st = (kWilkinsStationDepth - d0) / c;
  }
  m.add("release_at_interface_s", t_if);
  m.add("release_at_station_s", t_st);
  m.add("release_at_interface_sampled_s", release_time(times, v_if, 0.2e-6, u2));
  m.add("release_at_station_sampled_s", release_time(times, v_st, 0.2e-6, u2));
  m.add("release_at_interface_exact_s", rel.ta);
  m.add("release_at_interface_error_s", t_if - rel.ta);
  m.add("release_at_station_exact_s", rel.station);
  m.add("release_at_station_error_s", t_st - rel.station);
  std::vector<char> early(n);
  for (std::size_t k = 0; k < n; ++k) early[k] = times[k] > 0.2e-6 && times[k] < 1.3e-6;
  m.add("interface_velocity_plateau", masked_mean(v_if, early));
  // The rear free surface: HEL step (before the plastic wave arrives), peak, pull-back.
  const std::size_t kpk = std::size_t(std::max_element(v_fs.begin(), v_fs.end()) - v_fs.begin());
  const std::size_t kmin = std::size_t(std::min_element(v_fs.begin() + long(kpk), v_fs.end()) - v_fs.begin());
  m.add("free_surface_peak_velocity", v_fs[kpk]);
  m.add("free_surface_peak_time_s", times[kpk]);
  m.add("free_surface_min_after_peak", v_fs[kmin]);
  m.add("free_surface_min_time_s", times[kmin]);
  m.add("pull_back_velocity", v_fs[kpk] - v_fs[kmin]);
  const double t_el = (snaps[0].top - snaps[0].rear) / P.precursor_speed();
  const double t_pl = (snaps[0].top - snaps[0].rear) / P.plastic_speed();
  std::vector<char> step(n);
  for (std::size_t k = 0; k < n; ++k)
    step[k] = times[k] > t_el + 0.3 * (t_pl - t_el) && times[k] < t_el + 0.7 * (t_pl - t_el);
  m.add("free_surface_hel_step_velocity", masked_mean(v_fs, step));
  m.add("free_surface_hel_step_acoustic", 2 * P.middle().u);
  m.add("free_surface_release_time_s", release_time(times, v_fs, t_pl, v_fs[kpk]));
  m.add("end_time_s", times.back());
  m.add("separation_gap_end_m", snaps.back().flyer_low - snaps.back().top);
  // The contact under compression (before the release reaches the interface) must stay
  // closed: a gap there means the coupling let the plates part under load.
  double gap = -std::numeric_limits<double>::infinity();
  for (const auto& sn : snaps)
    if (sn.t < 0.9 * rel.ta) gap = std::max(gap, sn.flyer_low - sn.top);
  m.add("contact_gap_max_under_compression_m", gap);
  m.add("contact_gap_max_under_compression_cells", gap / h);
  bool finite = true;
  for (const auto& sn : snaps)
    for (double v : sn.target.v) finite = finite && std::isfinite(v);
  m.add_flag("finite", finite);

  // Files: this level's histories; the finest level's (the last written) profile and x-t.
  const Grid& g = scene.grid;
  char buf[256];
  std::string hist = "t,rear_z,v_free_surface,v_interface,v_station\n";
  for (std::size_t k = 0; k < n; ++k) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g\n", times[k], rear[k], v_fs[k], v_if[k], v_st[k]);
    hist += buf;
  }
  write_text_atomic(out_dir + "/free_surface_" + cells_tag(g) + ".csv", hist);
  write_text_atomic(out_dir + "/free_surface.csv", hist);
  auto rows_of = [&](const Snapshot& sn, bool with_time) {
    std::string text;
    const std::string tm = wilkins_body(scene, "target").material, fm = wilkins_body(scene, "flyer").material;
    for (int part = 0; part < 2; ++part) {
      const AxialColumn& c = part == 0 ? sn.target : sn.flyer;
      const double lo = part == 0 ? sn.rear : sn.flyer_low, hi = part == 0 ? sn.top : sn.flyer_back;
      for (std::size_t k = 0; k < sn.z.size(); ++k) {
        if (!(lo <= sn.z[k] && sn.z[k] <= hi)) continue;
        if (with_time)
          std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%s\n", sn.t, sn.z[k], c.sigma[k], (part == 0 ? tm : fm).c_str());
        else
          std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", sn.z[k], c.rho[k], c.v[k], c.p[k], c.szz[k],
                        c.sigma[k], (part == 0 ? tm : fm).c_str());
        text += buf;
      }
    }
    return text;
  };
  write_text_atomic(out_dir + "/profile.csv", "z,rho,u,p,sxx,sigma_xx,material\n" + rows_of(snaps[k2], false));
  std::string xt = "t,z,sigma_zz,material\n";
  for (const auto& sn : snaps) xt += rows_of(sn, true);
  write_text_atomic(out_dir + "/xt.csv", xt);
  return m;
}

}  // namespace crater
