#include "postprocess/metrics/spall_1d.hpp"

#include "postprocess/metrics/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "postprocess/metrics/axial_column.hpp"
#include "postprocess/metrics/fragments.hpp"
#include "postprocess/metrics/numpy_like.hpp"
#include "postprocess/metrics/wilkins_reference.hpp"
#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/registry.hpp"
#include "solve/materials/solid.hpp"
#include "solve/modes.hpp"

namespace crater {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPullBackDrop = 0.05;  // the minimum counts once the velocity fell 5 % of the peak
// The spall signal: the velocity rises again by 2 % of the peak after the minimum (the
// recompression of the spalled layer gives 33-41 m/s at 800 m/s; the sampled plateau's
// noise is about 1 m/s).
constexpr double kSignalRise = 0.02;
constexpr double kOnsetFactor = 10.0;   // growth has started where xi > 10 xi0 (a transient of 2.5 xi0 at the rear face as the shock reflects is not the spall)

// The target's material as the metrics read it: its EOS, the yield at rest (for the exact
// two-wave states) and the void growth's xi0, xi_c where it has one.
struct SpallMaterial {
  exact::EpMaterial ep;
  double c0 = 0;
  bool voids = false;
  double xi0 = kNaN, xic = kNaN, eta = kNaN;
};

const BodySpec& spall_body(const Scene& scene, const std::string& name) {
  for (const auto& b : scene.bodies)
    if (b.name == name) return b;
  throw InputError(scene.path + ": --metrics spall-1d needs a body '" + name + "'");
}

SpallMaterial spall_material(const Scene& scene, const std::string& name) {
  const MaterialSpec* spec = scene.material(name);
  if (!spec) throw InputError(scene.path + ": no material '" + name + "'");
  const auto models = materials::parse_material_models(name, spec->text);
  const auto phys = materials::make_physics(models);
  const auto* solid = dynamic_cast<const materials::Solid<materials::MieGruneisen>*>(phys.get());
  if (!solid || !models.yield)
    throw InputError(scene.path + ": --metrics spall-1d: material '" + name +
                     "' is not a Mie-Gruneisen solid with a strength model");
  const materials::MieGruneisen eos = solid->eos();
  SpallMaterial m;
  m.ep.rho0 = eos.rho0;
  m.ep.G = models.constants.G;
  m.ep.Y = models.yield->yield({});
  m.ep.pressure = [eos](double r, double e) { return eos.eval(r, r * e).p; };
  m.ep.rho_max = eos.s > 1.0 ? eos.rho0 * eos.s / (eos.s - 1.0) : 1e300;
  m.c0 = eos.c0;
  if (models.void_model) m.voids = true, m.xi0 = models.void_model->initial(), m.xic = models.void_model->critical(),
                              m.eta = models.void_model->params().eta;
  return m;
}

const std::vector<double>* field_or_null(const RunState& s, const std::string& path) {
  const FieldEntry* e = s.registry.find(path);
  return e ? e->data : nullptr;
}

// One checkpoint: the target along the axis (nodes strictly inside it), its fronts.
struct Column {
  double t = 0, rear = 0, top = 0;
  std::vector<double> z, depth, xi, sigma, mean;  // depth: Lagrangian, from the rear face
  std::vector<double> rho, v;
};

Column target_column(const RunState& s, const std::string& mat, const SpallMaterial& sm) {
  const Grid& g = s.grid();
  const std::string base = "materials/" + mat + "/";
  const std::vector<double>* f[4] = {field_or_null(s, base + "rho"), field_or_null(s, base + "rho_v"),
                                     field_or_null(s, base + "E"), field_or_null(s, base + "syy")};
  for (int q = 0; q < 4; ++q)
    if (!f[q]) throw InputError(s.scene.path + ": the checkpoint has no stress state of material " + mat);
  const std::vector<double>* xi = field_or_null(s, base + "xi");
  Column c;
  c.t = s.header.time;
  body_extent_z(s, "target", c.rear, c.top);
  const double h = g.h(1);
  double depth = 0.0, zprev = c.rear, rprev = kNaN;
  for (int j = 0; j <= g.cells[1]; ++j) {
    const double z = g.lower[1] + h * j;
    if (!(z > c.rear + h && z < c.top - h)) continue;
    const std::size_t p = g.node(0, j);
    const double r = (*f[0])[p], v = (*f[1])[p] / r, e = ((*f[2])[p] - 0.5 * r * v * v) / r;
    const double x = xi ? (*xi)[p] : 0.0, a = 1.0 - x;
    // The acting stress of the porous material: (1 - xi) times the matrix's, the matrix
    // EOS at rho / (1 - xi) (solid.hpp).
    const double pr = a * sm.ep.pressure(r / a, e), szz = a * (*f[3])[p];
    const double rr = r / sm.ep.rho0;
    depth += (z - zprev) * (std::isnan(rprev) ? rr : 0.5 * (rr + rprev));
    zprev = z, rprev = rr;
    c.z.push_back(z);
    c.depth.push_back(depth);
    c.xi.push_back(x);
    c.sigma.push_back(-pr + szz);
    c.mean.push_back(-pr);
    c.rho.push_back(r);
    c.v.push_back(v);
  }
  if (c.z.empty()) throw InputError(s.scene.path + ": the target has no node along the axis");
  return c;
}

// Where the heads of the two releases cross in the target: the flyer's (through the
// interface) and the rear face's, each the precursor's reflection from a free face that
// meets the plastic shock and runs on through the shocked state (release_head of
// wilkins_reference.hpp, Lagrangian). From the impact plane: the flyer's head at
// c2 (t - t_a(F)), the rear face's at W_p t_m(T) - c2 (t - t_m(T)).
struct Crossing {
  double t = kNaN, depth = kNaN;
  ReleaseHead flyer{}, target{};
};

Crossing release_crossing(const exact::EpMaterial& mat, double speed, double F, double T) {
  const exact::EpPiston piston(mat, 0.5 * speed);
  Crossing c;
  c.flyer = release_head({mat, piston, F});
  c.target = release_head({mat, piston, T});
  const double c2 = c.flyer.c2, xm = c.target.Wp * c.target.tm;
  c.t = 0.5 * (xm / c2 + c.flyer.ta + c.target.tm);
  c.depth = T - c2 * (c.t - c.flyer.ta);
  return c;
}

struct Plates {
  double F, T, V;
};

Plates plates(const Scene& scene) {
  const BodySpec &f = spall_body(scene, "flyer"), &t = spall_body(scene, "target");
  if (f.shape != "box" || t.shape != "box") throw InputError(scene.path + ": --metrics spall-1d: the plates are not boxes");
  return {f.upper[1] - f.lower[1], t.upper[1] - t.lower[1],
          std::hypot(f.velocity[0] - t.velocity[0], f.velocity[1] - t.velocity[1])};
}

}  // namespace

Json spall_1d_reference(const Scene& scene) {
  const Plates g = plates(scene);
  const SpallMaterial sm = spall_material(scene, spall_body(scene, "target").material);
  const Crossing c = release_crossing(sm.ep, g.V, g.F, g.T);
  const exact::EpPiston piston(sm.ep, 0.5 * g.V);
  Json j = Json::object();
  j["flyer_thickness_mm"] = 1e3 * g.F;
  j["target_thickness_mm"] = 1e3 * g.T;
  j["impact_speed_m_s"] = g.V;
  j["rho0"] = sm.ep.rho0;
  j["c0_m_s"] = sm.c0;
  j["yield_stress_at_rest"] = sm.ep.Y;
  j["void_growth"] = sm.voids;
  if (sm.voids) j["initial_porosity"] = sm.xi0, j["critical_porosity"] = sm.xic, j["viscosity"] = sm.eta;
  Json two = Json::object();
  two["middle"] = exact::to_json(piston.middle());
  two["behind"] = exact::to_json(piston.behind());
  two["precursor_speed_m_per_s"] = piston.precursor_speed();
  two["plastic_speed_m_per_s"] = piston.plastic_speed();
  two["source"] = "exact two-wave jump conditions (solve/exact/ep_piston.cpp): a piston at half the impact speed, "
                  "perfectly plastic at the target's yield stress at rest";
  j["exact_two_wave"] = two;
  j["free_surface_peak_acoustic_m_s"] = 2 * piston.behind().u;
  j["spall_plane_depth_acoustic_mm"] = 1e3 * g.F;
  j["release_crossing_depth_mm"] = 1e3 * c.depth;
  j["release_crossing_time_s"] = c.t;
  Json sp = Json::object();
  sp["precursor"] = c.flyer.De;
  sp["plastic_shock"] = c.flyer.Wp;
  sp["release_in_precursor_state"] = c.flyer.c1;
  sp["release_in_shocked_state"] = c.flyer.c2;
  j["lagrangian_speeds_m_per_s"] = sp;
  j["release_crossing_method"] =
      "Lagrangian, from the impact plane x (into the target): at each free face (the flyer's back, thickness F; the "
      "target's rear face, thickness T) the precursor (D_e) reflects, its head runs back through the precursor state "
      "at c1 and meets the plastic shock (W_p) at t_m(L) = (L + c1 L / D_e) / (W_p + c1), then runs on through the "
      "shocked state at c2. The flyer's head is at x = c2 (t - t_a(F)), t_a(F) = t_m(F) (1 + W_p / c2) its arrival at "
      "the interface; the rear face's at x = W_p t_m(T) - c2 (t - t_m(T)). They cross at t* = (W_p t_m(T) / c2 + "
      "t_a(F) + t_m(T)) / 2, depth T - c2 (t* - t_a(F)) from the rear face. The acoustic estimate (one wave speed for "
      "every wave) is depth = F.";
  j["spall_strength_formula"] = "sigma_sp = rho0 c0 dU / 2 (acoustic; dU = pullback_m_s, c0 the bulk sound speed "
                                "of the target's EOS)";
  return j;
}

MetricList spall_1d_metrics(const RunFolder& run, const std::string& out_dir) {
  std::vector<Column> cols;
  Scene scene;
  SpallMaterial sm;
  std::string tmat;
  std::vector<Fragment> fragments;  // of the last checkpoint
  for (const auto& path : run.checkpoints) {
    RunState s = load_run_state(path, attach_mode);
    if (&path == &run.checkpoints.back()) fragments = fragments_of(s);
    if (cols.empty()) {
      scene = s.scene;
      tmat = spall_body(scene, "target").material;
      sm = spall_material(scene, tmat);
    }
    cols.push_back(target_column(s, tmat, sm));
  }
  const Plates geo = plates(scene);
  const Crossing cross = release_crossing(sm.ep, geo.V, geo.F, geo.T);
  const std::size_t n = cols.size();
  std::vector<double> times(n), rear(n), xmax(n);
  for (std::size_t k = 0; k < n; ++k) {
    times[k] = cols[k].t, rear[k] = cols[k].rear;
    xmax[k] = *std::max_element(cols[k].xi.begin(), cols[k].xi.end());
  }
  MetricList m;
  m.add_flag("void_growth", sm.voids);
  double spall_depth = kNaN;
  // Porosity: peak, growth onset, first failure and the spall plane.
  if (sm.voids) {
    const double peak = *std::max_element(xmax.begin(), xmax.end());
    m.add("peak_porosity", peak);
    std::size_t kon = n, kf = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (kon == n && xmax[k] > kOnsetFactor * sm.xi0) kon = k;
      if (kf == n && xmax[k] >= sm.xic) kf = k;
    }
    auto at_peak = [&](std::size_t k, double& depth, double& z) {
      const auto& c = cols[k];
      const std::size_t j = std::size_t(std::max_element(c.xi.begin(), c.xi.end()) - c.xi.begin());
      depth = c.depth[j], z = c.z[j];
    };
    double d_on = kNaN, z_on = kNaN;
    if (kon < n) at_peak(kon, d_on, z_on);
    m.add("growth_onset_time_s", kon < n ? times[kon] : kNaN);
    m.add("growth_onset_depth_mm", 1e3 * d_on);
    m.add_flag("failed", kf < n);
    double d = kNaN, dcur = kNaN, zs = kNaN, width = kNaN;
    if (kf < n) {
      // The middle of the nodes at xi_c in the first failed checkpoint.
      const auto& c = cols[kf];
      double sd = 0, sz = 0, lo = 1e300, hi = -1e300;
      int cnt = 0;
      for (std::size_t j = 0; j < c.xi.size(); ++j)
        if (c.xi[j] >= sm.xic) sd += c.depth[j], sz += c.z[j], lo = std::min(lo, c.depth[j]), hi = std::max(hi, c.depth[j]), ++cnt;
      d = sd / cnt, zs = sz / cnt, dcur = zs - c.rear, width = hi - lo;
    }
    // Where xi peaks in the last checkpoint before the first failure, to a fraction of a
    // cell: the vertex of the parabola through log xi at the largest node and its two
    // neighbours (the nodes at xi_c are capped there, so the failed checkpoint has no peak).
    double d_peak = kNaN;
    if (kf < n && kf > 0) {
      const auto& c = cols[kf - 1];
      const std::size_t j = std::size_t(std::max_element(c.xi.begin(), c.xi.end()) - c.xi.begin());
      d_peak = c.depth[j];
      if (j > 0 && j + 1 < c.xi.size() && c.xi[j - 1] > 0 && c.xi[j + 1] > 0) {
        const double ym = std::log(c.xi[j - 1]), y0 = std::log(c.xi[j]), yp = std::log(c.xi[j + 1]);
        const double curv = ym - 2 * y0 + yp;
        const double off = curv < 0 ? std::clamp(0.5 * (ym - yp) / curv, -0.5, 0.5) : 0.0;
        d_peak = off >= 0 ? c.depth[j] + off * (c.depth[j + 1] - c.depth[j]) : c.depth[j] + off * (c.depth[j] - c.depth[j - 1]);
      }
    }
    m.add("first_failure_time_s", kf < n ? times[kf] : kNaN);
    m.add("spall_plane_depth_mm", 1e3 * d_peak);
    spall_depth = d_peak;
    m.add("spall_plane_failed_nodes_depth_mm", 1e3 * d);
    m.add("spall_plane_depth_current_mm", 1e3 * dcur);
    m.add("spall_plane_z_mm", 1e3 * zs);
    m.add("failed_zone_width_at_first_failure_mm", 1e3 * width);
    m.add("spall_plane_minus_acoustic_pct_of_flyer", 100 * (d_peak - geo.F) / geo.F);
    m.add("spall_plane_minus_crossing_pct_of_flyer", 100 * (d_peak - cross.depth) / geo.F);
    double d_end = kNaN, z_end = kNaN;
    at_peak(n - 1, d_end, z_end);
    m.add("porosity_peak_depth_at_end_mm", 1e3 * d_end);
    // The failed zone at the end (Lagrangian extent of the nodes at xi_c).
    double lo = 1e300, hi = -1e300;
    for (std::size_t j = 0; j < cols.back().xi.size(); ++j)
      if (cols.back().xi[j] >= sm.xic) lo = std::min(lo, cols.back().depth[j]), hi = std::max(hi, cols.back().depth[j]);
    m.add("failed_zone_width_at_end_mm", hi >= lo ? 1e3 * (hi - lo) : 0.0);
  }
  // The largest tension in the target (tension positive).
  double smax = -1e300, pmax = -1e300, s_t = kNaN, s_d = kNaN;
  for (const auto& c : cols)
    for (std::size_t j = 0; j < c.z.size(); ++j) {
      if (c.sigma[j] > smax) smax = c.sigma[j], s_t = c.t, s_d = c.depth[j];
      pmax = std::max(pmax, c.mean[j]);
    }
  m.add("peak_tension_sigma_zz_gpa", 1e-9 * smax);
  m.add("peak_tension_time_s", s_t);
  m.add("peak_tension_depth_mm", 1e3 * s_d);
  m.add("peak_mean_tension_gpa", 1e-9 * pmax);
  // The rear free surface.
  std::vector<double> v = gradient(rear, times);
  for (double& x : v) x = -x;
  const std::size_t kpk = std::size_t(std::max_element(v.begin(), v.end()) - v.begin());
  std::size_t kmin = n;
  for (std::size_t k = kpk; k < n; ++k)
    if (v[k] < (1 - kPullBackDrop) * v[kpk]) { kmin = k; break; }
  bool signal = false;
  if (kmin < n) {
    while (kmin + 1 < n && v[kmin + 1] <= v[kmin]) ++kmin;
    for (std::size_t k = kmin; k < n; ++k) signal = signal || v[k] > v[kmin] + kSignalRise * v[kpk];
  }
  const double vmin = kmin < n ? v[kmin] : kNaN, dU = v[kpk] - vmin;
  m.add("free_surface_peak_m_s", v[kpk]);
  m.add("free_surface_peak_time_s", times[kpk]);
  m.add("free_surface_min_m_s", vmin);
  m.add("free_surface_min_time_s", kmin < n ? times[kmin] : kNaN);
  m.add("pullback_m_s", dU);
  m.add("spall_strength_gpa", 1e-9 * 0.5 * sm.ep.rho0 * sm.c0 * dU);
  m.add_flag("spall_signal", signal);
  m.add("end_time_s", times.back());
  // The layer behind the spall plane at the end: its mean velocity away from the target
  // (mass-weighted along the axis), what a scab cut off at the plane carries.
  if (sm.voids) {
    const double d = spall_depth;
    auto layer_velocity = [&](const Column& c) {
      double mv = 0.0, mm = 0.0;
      for (std::size_t j = 0; j < c.z.size(); ++j)
        if (c.depth[j] <= d) mv += c.rho[j] * c.v[j], mm += c.rho[j];
      return mm > 0 ? -mv / mm : kNaN;
    };
    m.add("layer_velocity_behind_spall_plane_m_s", layer_velocity(cols.back()));
    // At the first failure: what the layer carries when it starts to come off (a scab cut
    // off there keeps it; the porous zone of a damage-only run pulls it back after).
    std::size_t kf = n;
    for (std::size_t k = 0; k < n; ++k)
      if (xmax[k] >= sm.xic) { kf = k; break; }
    m.add("layer_velocity_at_first_failure_m_s", kf < n ? layer_velocity(cols[kf]) : kNaN);
  }
  // With cracks ([cracks] enabled): the scab is the piece of the target that holds its rear
  // face (the lowest); its thickness as the target's thickness at its mass
  // (mass / (rho0 pi R^2): Lagrangian, comparable with the spall plane's depth) and as it
  // stands, its centre-of-mass velocity away from the target and its momentum.
  if (scene.cracks.enabled) {
    std::vector<const Fragment*> pieces;
    for (const auto& f : fragments)
      if (f.body == "target") pieces.push_back(&f);
    m.add("target_fragments", double(pieces.size()));
    const Fragment* scab = nullptr;
    if (pieces.size() > 1)
      for (const Fragment* f : pieces)
        if (!scab || f->lower < scab->lower) scab = f;
    const double R = scene.grid.upper[0] - scene.grid.lower[0];
    const double area = scene.grid.axisymmetric() ? M_PI * R * R : R;
    m.add_flag("scab_detached", scab != nullptr);
    m.add("scab_thickness_mm", scab ? 1e3 * scab->mass_kg / (sm.ep.rho0 * area) : kNaN);
    m.add("scab_extent_mm", scab ? 1e3 * (scab->upper - scab->lower) : kNaN);
    m.add("scab_velocity_m_s", scab ? -scab->velocity[1] : kNaN);
    m.add("scab_momentum_kg_m_s", scab ? -scab->momentum[1] : kNaN);
    m.add("scab_mass_kg", scab ? scab->mass_kg : kNaN);
  }

  // Files: the free-surface history; xi and the stresses along the target at the first
  // failure (or the peak porosity's checkpoint) and at the end.
  const std::string tag = cells_tag(scene.grid);
  char buf[256];
  std::string hist = "t,rear_z,v_free_surface,xi_max\n";
  for (std::size_t k = 0; k < n; ++k) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g\n", times[k], rear[k], v[k], xmax[k]);
    hist += buf;
  }
  write_text_atomic(out_dir + "/free_surface_" + tag + ".csv", hist);
  std::size_t kf = n;
  for (std::size_t k = 0; k < n && sm.voids; ++k)
    if (xmax[k] >= sm.xic) { kf = k; break; }
  if (kf == n) kf = std::size_t(std::max_element(xmax.begin(), xmax.end()) - xmax.begin());
  std::string prof = "t,depth_lagrangian,z,xi,sigma_zz,mean_stress\n";
  for (std::size_t k : {kf, n - 1})
    for (std::size_t j = 0; j < cols[k].z.size(); ++j) {
      const auto& c = cols[k];
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", c.t, c.depth[j], c.z[j], c.xi[j], c.sigma[j], c.mean[j]);
      prof += buf;
    }
  write_text_atomic(out_dir + "/porosity_" + tag + ".csv", prof);
  return m;
}

}  // namespace crater
