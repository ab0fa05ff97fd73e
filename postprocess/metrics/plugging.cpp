#include "postprocess/metrics/plugging.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>

#include "core/errors.hpp"
#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/metrics/fragments.hpp"
#include "solve/modes.hpp"

namespace crater {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kOutflowLoss = 1e-4;   // the measured time ends before the projectile loses this share through a side
constexpr double kSettleWindow = 20e-6; // s: the residual velocity has settled if it moved little over this time
constexpr double kSettleShare = 0.01;   // ... by at most this share of the impact speed
constexpr double kPlugShare = 0.1;      // a plug holds at least this share of rho pi a^2 T
constexpr std::size_t kMaxCsvRows = 4000;
constexpr std::size_t kPictureCheckpoints = 6;  // checkpoints whose fronts the pictures draw

const BodySpec& plugging_body(const Scene& scene, const std::string& name) {
  for (const auto& b : scene.bodies)
    if (b.name == name) return b;
  throw InputError(scene.path + ": --metrics plugging needs a body '" + name + "'");
}

std::size_t material_index(const BudgetSeries& b, const std::string& name, const Scene& scene) {
  for (std::size_t m = 0; m < b.materials.size(); ++m)
    if (b.materials[m] == name) return m;
  throw InputError(scene.path + ": --metrics plugging: the budget log has no material '" + name + "'");
}

// The plate's pieces of one checkpoint: the main part, the plug (if has_plug) and the
// number of the others.
struct PlatePieces {
  double t = 0;
  Fragment main;
  bool has_plug = false;
  Fragment plug;
  int debris = 0;
};

PlatePieces plate_pieces(const RunState& s, double a, double plug_min_kg) {
  PlatePieces out;
  out.t = s.header.time;
  std::vector<Fragment> pieces;
  for (auto& f : fragments_of(s))
    if (f.body == "target") pieces.push_back(std::move(f));  // by descending mass
  if (pieces.empty()) return out;
  out.main = pieces[0];
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    if (!out.has_plug && pieces[k].centre[0] < a && pieces[k].mass_kg >= plug_min_kg)
      out.plug = pieces[k], out.has_plug = true;
    else
      ++out.debris;
  }
  return out;
}

// The checkpoint's fronts as rows time_us,front,body,crack,index,r_mm,z_mm (mm, us).
std::string front_rows(const RunState& s) {
  std::string text;
  char buf[128];
  for (const auto& f : s.fronts)
    for (std::size_t k = 0; k < f.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,", 1e6 * s.header.time);
      text += buf + f.name + "," + f.body + (f.crack ? ",1," : ",0,");
      std::snprintf(buf, sizeof buf, "%zu,%.5f,%.5f\n", k, 1e3 * f.x[k], 1e3 * f.y[k]);
      text += buf;
    }
  return text;
}

}  // namespace

MetricList plugging_metrics(const RunFolder& run, const BudgetSeries& b, const std::string& out_dir) {
  RunState first = load_run_state(run.checkpoints.front(), attach_mode);
  const Scene scene = first.scene;  // a copy: `first` is moved into the scan below
  if (!scene.grid.axisymmetric()) throw InputError(scene.path + ": --metrics plugging needs an axisymmetric scene");
  const BodySpec& proj = plugging_body(scene, "projectile");
  const BodySpec& plate = plugging_body(scene, "target");
  if (proj.shape != "cylinder") throw InputError(scene.path + ": --metrics plugging: the projectile must be a cylinder");
  if (plate.shape != "box") throw InputError(scene.path + ": --metrics plugging: the target must be a box");
  for (const auto& other : scene.bodies)
    if (other.name != proj.name && other.material == proj.material)
      throw InputError(scene.path + ": --metrics plugging: body '" + other.name + "' shares the projectile's material '" +
                       proj.material + "' (its budget would not be the projectile's)");
  if (b.rows.empty()) throw InputError(run.dir + ": --metrics plugging: the run has no budget log");
  const std::size_t mp = material_index(b, proj.material, scene);
  const double a = proj.radius, T = plate.upper[1] - plate.lower[1];
  const double vi = std::hypot(proj.velocity[0], proj.velocity[1]);
  if (!(vi > 0)) throw InputError(scene.path + ": --metrics plugging: the projectile does not move");
  const double dir = proj.velocity[1] < 0 ? -1.0 : 1.0;  // along z, the impact's sense
  double rho_plate = kNaN;
  for (const auto& f : fragments_of(first))
    if (f.body == "target" && f.volume_m3 > 0) rho_plate = f.mass_kg / f.volume_m3;
  const double plug_nominal = rho_plate * M_PI * a * a * T;

  // The projectile's velocity per step, up to the measured end.
  using Q = BudgetSeries::Quantity;
  const double m0 = b.at(0, mp, Q::mass);
  std::size_t kend = b.rows.size() - 1;
  bool left_grid = false;
  for (std::size_t k = 0; k < b.rows.size(); ++k)
    if (b.outflow(k, mp, Q::mass) > kOutflowLoss * m0) {
      kend = k > 0 ? k - 1 : 0, left_grid = true;
      break;
    }
  auto time = [&](std::size_t k) { return b.rows[k][0]; };
  auto velocity = [&](std::size_t k) { return dir * b.at(k, mp, Q::momentum_y) / b.at(k, mp, Q::mass); };
  const double t_end = time(kend), v_end = velocity(kend);
  std::size_t kw = kend;
  while (kw > 0 && time(kw) > t_end - kSettleWindow) --kw;
  const double drift = velocity(kw) - v_end;
  const bool settled = time(kend) - time(kw) >= 0.99 * kSettleWindow && std::fabs(drift) <= kSettleShare * vi;

  // The plate's pieces per checkpoint of the measured time.
  bool perforated = false;
  double t_sep = kNaN;
  std::size_t sep_index = 0;
  PlatePieces last_plug, last;
  bool have_plug_whole = false;
  const double h = scene.grid.h(1), floor_z = scene.grid.lower[1] + 2 * h;
  std::vector<std::string> fronts;  // per checkpoint, its rows of the fronts CSV
  for (const auto& path : run.checkpoints) {
    RunState s = &path == &run.checkpoints.front() ? std::move(first) : load_run_state(path, attach_mode);
    if (s.header.time > t_end * (1 + 1e-12)) break;
    fronts.push_back(front_rows(s));
    PlatePieces p = plate_pieces(s, a, kPlugShare * plug_nominal);
    if (p.has_plug && !perforated) perforated = true, t_sep = p.t, sep_index = fronts.size() - 1;
    if (p.has_plug && p.plug.lower >= floor_z) last_plug = p, have_plug_whole = true;
    last = std::move(p);
  }

  // The residual velocity of a perforation: the velocity at the end of the 20 us window
  // after the plug's separation over which the projectile's velocity varies least (its
  // largest less its smallest value), the plateau of the free projectile. The end velocity
  // alone is not it: later the rest of the plug and the band's shards meet the open side (at
  // 0.1 mm and 298 m/s what is left of the plug in the grid is pulled out at up to 485 m/s,
  // and the projectile slows from its 219.0 m/s plateau of 64-150 us to 217.8 m/s by
  // 170 us); the first window that drifts by less than 1 % of vi is not it either (at 0.5 mm
  // it ends at 137 us at 151.4 m/s while the projectile still slows to 149.8 m/s).
  double v_res = v_end, t_res = t_end, range_res = kNaN;
  bool settled_res = settled;
  if (perforated) {
    std::size_t k0 = 0;
    while (k0 <= kend && time(k0) < t_sep) ++k0;
    // Sliding window [k, kw2] (kw2 the first step kSettleWindow after k), its largest and
    // smallest velocity by monotone deques of step indices.
    std::deque<std::size_t> hi, lo;
    std::size_t kw2 = k0;
    for (std::size_t k = k0; k <= kend; ++k) {
      while (kw2 <= kend && time(kw2) < time(k) + kSettleWindow) {
        while (!hi.empty() && velocity(hi.back()) <= velocity(kw2)) hi.pop_back();
        while (!lo.empty() && velocity(lo.back()) >= velocity(kw2)) lo.pop_back();
        hi.push_back(kw2), lo.push_back(kw2), ++kw2;
      }
      if (kw2 > kend) break;  // the window [k, kw2] must end within the measured time
      while (hi.front() < k) hi.pop_front();
      while (lo.front() < k) lo.pop_front();
      const double range = std::max(velocity(hi.front()), velocity(kw2)) - std::min(velocity(lo.front()), velocity(kw2));
      if (!(range >= range_res)) range_res = range, v_res = velocity(kw2), t_res = time(kw2);
    }
    settled_res = range_res <= kSettleShare * vi;
  }

  std::string outcome = "perforated";
  if (!perforated) outcome = v_end < -kSettleShare * vi ? "rebound" : v_end <= kSettleShare * vi ? "arrested" : "penetrating";
  MetricList m;
  m.add("impact_velocity_m_s", vi);
  m.add_flag("perforated", perforated);
  m.add_word("outcome", outcome);
  m.add("residual_velocity_m_s", perforated ? v_res : 0.0);
  m.add("residual_time_us", 1e6 * t_res);
  m.add_flag("residual_settled", settled_res);
  m.add("residual_range_m_s", range_res);
  m.add("projectile_end_velocity_m_s", v_end);
  m.add("projectile_end_drift_m_s", drift);
  m.add("measured_end_time_us", 1e6 * t_end);
  m.add_flag("projectile_left_grid", left_grid);
  m.add("plug_separation_time_us", 1e6 * t_sep);
  m.add("plug_time_us", have_plug_whole ? 1e6 * last_plug.t : kNaN);
  m.add("plug_mass_g", have_plug_whole ? 1e3 * last_plug.plug.mass_kg : kNaN);
  m.add("plug_velocity_m_s", have_plug_whole ? dir * last_plug.plug.velocity[1] : kNaN);
  m.add("plug_nominal_mass_g", 1e3 * plug_nominal);
  m.add_count("plate_debris_pieces", last.debris);
  m.add("projectile_kinetic_loss_pct",
        100.0 * (1.0 - b.at(kend, mp, Q::kinetic) / std::max(b.at(0, mp, Q::kinetic), 1e-300)));
  // The plate's rear face under the projectile's edge is where its dish shows: the main
  // part's lowest point at the end (mm below its rear face at rest).
  m.add("plate_dish_mm", last.main.mass_kg > 0 ? 1e3 * (plate.lower[1] - last.main.lower) : kNaN);

  std::string csv = "t_s,projectile_velocity_m_s,projectile_mass_kg\n";
  const std::size_t stride = std::max<std::size_t>(1, (kend + kMaxCsvRows) / kMaxCsvRows);
  char buf[160];
  for (std::size_t k = 0; k <= kend; k += stride) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", time(k), velocity(k), b.at(k, mp, Q::mass) * (b.axisymmetric ? 2 * M_PI : 1.0));
    csv += buf;
  }
  write_text_atomic(out_dir + "/projectile_" + cells_tag(scene.grid) + ".csv", csv);

  // The fronts for the pictures: six checkpoints spread evenly over the measured time, and
  // the plug's separation.
  std::string ftext = "time_us,front,body,crack,index,r_mm,z_mm\n";
  const std::size_t nf = fronts.size();
  const std::size_t last_q = kPictureCheckpoints - 1;
  for (std::size_t k = 0; k < nf; ++k) {
    bool pick = nf <= kPictureCheckpoints || (perforated && k == sep_index);
    for (std::size_t q = 0; q <= last_q && !pick; ++q) pick = k == (q * (nf - 1) + last_q / 2) / last_q;
    if (pick) ftext += fronts[k];
  }
  write_text_atomic(out_dir + "/fronts_" + cells_tag(scene.grid) + ".csv", ftext);
  return m;
}

}  // namespace crater
