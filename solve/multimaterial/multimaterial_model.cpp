#include "solve/multimaterial/multimaterial_model.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "solve/scheme_setup.hpp"

namespace crater::multimaterial {

MultiModel::MultiModel(const Scene& scene)
    : scene_(scene), grid_(scene.grid), sides_(SideRules::of(scheme_boundaries(scene))),
      mats_(build_materials(scene, grid_)), level_sets_(scene, grid_, sides_),
      coupling_(make_coupling(scene, grid_)), motion_(scene, grid_, sides_),
      outflow_(grid_, scheme_boundaries(scene), mats_.size()) {
  if (scene.diagnostics.step_budgets) diagnostics_ = std::make_unique<StepDiagnostics>(scene, grid_);
  if (scene.interfaces.correction == "budget" || scene.interfaces.correction == "budget_momentum")
    correction_ = std::make_unique<ConservationCorrection>(grid_, scene.interfaces.correction == "budget_momentum",
                                                           scene.interfaces.correction_band == "inside",
                                                           outflow_.open_sides());
  if (scene.cracks.enabled) {
    // Model only what the scene requires: cracks need a body that may crack ([[body]]
    // cracks, default true) made of a material that can fail.
    bool any = false;
    for (const auto& b : scene.bodies) {
      if (!b.cracks) continue;
      for (const auto& m : mats_)
        if (m.name == b.material) any = any || m.models.damage_model || m.models.void_model;
    }
    if (!any)
      throw InputError(scene.path + ": [cracks] enabled = true, but no material of the bodies that may crack (cracks "
                       "= true) has a damage model (enable [materials.NAME.damage]) that could fail");
    cracks_ = std::make_unique<Cracks>(scene, grid_, sides_);
  }
  build_stages();
}

void MultiModel::build_stages() {
  stages_.clear();
  auto add = [&](std::string name, std::function<void(StepContext&)> run) {
    stages_.push_back({std::move(name), std::move(run)});
  };
  // The level sets are a function of the fronts only: recomputed after a restart, reused
  // from the end of the previous step otherwise (the same numbers either way).
  add("level sets", [this](StepContext& c) {
    if (!phi_valid_) level_sets_.project(c.s.fronts, mats_);
  });
  if (diagnostics_) add("diagnostics: before coupling", [this](StepContext&) { diagnostics_->before_coupling(mats_); });
  if (correction_)
    add("conservation correction: start", [this](StepContext&) {
      correction_->start(mats_);
      outflow_start_ = outflow_.totals();
      wall_start_ = outflow_.wall_totals();
    });
  add("coupling", [this](StepContext&) { fill(); });
  if (diagnostics_) add("diagnostics: after coupling", [this](StepContext&) { diagnostics_->after_coupling(mats_); });
  add("front velocity", [this](StepContext&) { motion_.start(mats_); });
  const bool sides = outflow_.any_open_side() || outflow_.any_wall_side();
  if (sides) add("boundary outflow: before march", [this](StepContext&) { outflow_.before_march(mats_); });
  add("march", [this](StepContext& c) { march(c); });
  if (sides) add("boundary outflow", [this](StepContext& c) { outflow_.after_march(mats_, c.dt); });
  add("exchange", [this](StepContext& c) { coupling_->exchange(mats_, c.dt); });
  if (diagnostics_) add("diagnostics: after march", [this](StepContext&) { diagnostics_->after_march(mats_); });
  add("front motion", [this](StepContext& c) { motion_.advance(c.s.fronts, mats_, c.t, c.dt); });
  add("level sets of the moved fronts", [this](StepContext& c) {
    level_sets_.project(c.s.fronts, mats_);
    phi_valid_ = true;
  });
  if (cracks_)
    add("cracks", [this](StepContext& c) {
      cracks_->grow(c.s.fronts, mats_, level_sets_, c.t + c.dt);
      crack_log_.append(cracks_->log_row(c.t + c.dt, double(c.s.header.cycle + 1)));
    });
  if (correction_)
    add("conservation correction", [this](StepContext& c) {
      const std::size_t nm = mats_.size();
      ConservationCorrection::StepFlows f;
      f.power.resize(nm), f.force_y.resize(nm), f.mass_out.resize(nm), f.energy_out.resize(nm);
      f.momentum_y_out.resize(nm);
      const auto& tot = outflow_.totals();
      const auto& wall = outflow_.wall_totals();
      for (std::size_t q = 0; q < nm; ++q) {
        f.power[q] = coupling_->interface_power(q);
        f.force_y[q] = coupling_->interface_force_y(q);
        f.mass_out[q] = tot[q][0] - outflow_start_[q][0];
        f.energy_out[q] = tot[q][3] - outflow_start_[q][3];
        // What left through the open sides and what the walls took (their impulse).
        f.momentum_y_out[q] = (tot[q][2] - outflow_start_[q][2]) +
                              (q < wall.size() && q < wall_start_.size() ? wall[q][2] - wall_start_[q][2] : 0.0);
      }
      correction_->apply(mats_, f, c.dt);
    });
  if (diagnostics_)
    add("diagnostics: after step", [this](StepContext& c) { diagnostics_->after_step(mats_, c.s.fronts, c.t + c.dt); });
  add("budgets", [this](StepContext& c) {
    log_.append(
        budget_row(c.t + c.dt, double(c.s.header.cycle + 1), budgets(), outflow_.totals(), outflow_.wall_totals()));
  });
  stage_seconds_.assign(stages_.size(), 0.0);
}

std::vector<std::string> MultiModel::stage_names() const {
  std::vector<std::string> n;
  for (const auto& st : stages_) n.push_back(st.name);
  return n;
}

void MultiModel::set_output_folder(const std::string& folder) {
  if (diagnostics_) diagnostics_->set_folder(folder);
}

std::shared_ptr<MultiModel> MultiModel::attach(RunState& s) {
  auto m = std::make_shared<MultiModel>(s.scene);
  const Grid& g = s.grid();
  for (auto& mat : m->mats_)
    for (const auto& a : mat.solver->arrays()) {
      std::string name = a.name;
      if (name.rfind("node/", 0) == 0) name = name.substr(5);
      s.registry.add("materials/" + mat.name + "/" + name,
                     a.location == cese::Location::node ? Location::node : Location::cell, *a.data, g);
    }
  m->log_.columns = m->budget_columns();
  s.registry.add_series("multimaterial/budget", m->log_.columns, m->log_.data);
  if (m->cracks_) {
    m->crack_log_.columns = Cracks::log_columns();
    s.registry.add_series("multimaterial/cracks", m->crack_log_.columns, m->crack_log_.data);
  }
  s.model = m;
  return m;
}

void MultiModel::project(RunState& s, bool cells) {
  level_sets_.project(s.fronts, mats_);
  if (cells) level_sets_.cells(s.fronts, s.levelsets);
}

void MultiModel::set_initial(RunState& s) {
  level_sets_.project(s.fronts, mats_);
  const Grid& g = grid_;
  const double on_edge = 1e-9 * g.hmin();
  const int nx = g.cells[0] + 1, ny = g.cells[1] + 1;
  for (auto& m : mats_) {
    const std::size_t nw = m.primitive_names.size();
    std::vector<double> w(std::size_t(nx) * ny * nw);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t p = g.node(i, j);
        double* out = &w[(std::size_t(j) * nx + i) * nw];
        for (std::size_t c = 0; c < nw; ++c) out[c] = m.dormant[c];
        int best = -1;
        double best_phi = on_edge;
        for (int b : m.bodies)
          if (level_sets_.body(b)[p] <= best_phi) best = b, best_phi = level_sets_.body(b)[p];
        if (best < 0) continue;
        const BodySpec& body = scene_.bodies[std::size_t(best)];
        m.iface->body_state(body.velocity[0], body.velocity[1], body.temperature, out);
      }
    m.solver->set_initial([&](double x, double y, double* out) {
      const int i = std::clamp(int(std::lround((x - g.lower[0]) / g.h(0))), 0, nx - 1);
      const int j = std::clamp(int(std::lround((y - g.lower[1]) / g.h(1))), 0, ny - 1);
      const double* v = &w[(std::size_t(j) * nx + i) * nw];
      for (std::size_t c = 0; c < nw; ++c) out[c] = v[c];
    });
  }
  fill();
  project(s, true);
  phi_valid_ = true;
  // Row 0 of the budget log: the initial state.
  log_.flushed = true;
  log_.append(budget_row(0.0, 0.0, budgets(), outflow_.totals(), outflow_.wall_totals()));
  if (cracks_) {
    crack_log_.flushed = true;
    crack_log_.append(cracks_->log_row(0.0, 0.0));
  }
}

void MultiModel::resume_outflow() {
  const auto rows = log_.rows();
  if (!rows.empty()) outflow_.restore(outflow_of_row(rows.back(), mats_.size()), wall_of_row(rows.back(), mats_.size()));
  if (cracks_) {
    const auto crows = crack_log_.rows();
    if (!crows.empty()) cracks_->restore(Cracks::of_row(crows.back()));
  }
}

void MultiModel::fill() {
  counts_ = coupling_->fill(mats_);
  repaired_ += counts_.repaired;
  acoustic_ += counts_.acoustic;
}

double MultiModel::stable_dt(double cfl) const {
  const auto t0 = std::chrono::steady_clock::now();
  // Each solver's speeds over the vertices it marched; the others hold the dormant state
  // (the coupling put it there and no march touched it since: see march()), whose speed
  // stands for them all (a signal speed is a function of the state alone). The maximum is
  // that of a scan of every vertex, bit for bit, without the scan of the dormant part.
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& m : mats_) {
    bool outside = false;
    double smax = m.solver->max_speed_marched(outside);
    if (outside) {
      double Ud[kMaxComponents], s = 0.0, x = grid_.xn(0);
      m.physics->to_conserved(m.dormant.data(), Ud);
      const double* U[kMaxComponents];
      for (int c = 0; c < m.physics->components(); ++c) U[c] = Ud + c;
      const PointRow row{1, U, U, U, &x, grid_.yn(0)};
      m.physics->signal_speeds(row, nullptr, nullptr, &s);
      smax = std::max(smax, s);
    }
    if (!(smax > 0.0) || !std::isfinite(smax))
      throw RunError("multimaterial: no finite positive signal speed for the time step in material '" + m.name +
                     "' at cycle " + std::to_string(m.solver->cycle()));
    dt = std::min(dt, cfl * grid_.hmin() / smax);
  }
  stable_dt_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return dt;
}

std::string MultiModel::fastest_signal() const {
  const double band = scene_.interfaces.band_cells * grid_.hmin();
  double best = -1.0;
  std::string where = "no vertex in any material's region";
  for (const auto& m : mats_) {
    int i, j;
    const double s = m.solver->fastest_vertex(&m.phi, band, i, j);
    if (!(s > best)) continue;
    best = s;
    char b[160];
    std::snprintf(b, sizeof b, "a signal speed of %.3e m/s in material '%s' at ", s, m.name.c_str());
    where = b + m.solver->vertex_text(i, j);
  }
  return where;
}

// Rows without a vertex in the material's region or band hold its dormant state, which
// the coupling resets every step and nothing in the region reads within a step (see
// ghost_fluid.cpp): the solver leaves them out. In the rows it marches it leaves out the
// columns more than one vertex away from the region and band in that row and the rows
// next to it: those vertices and all they read hold the dormant state at rest with zero
// slopes, which a march keeps bit for bit where its conserved components are exact in
// binary (at rest, zero stress, integer reference densities and temperatures: every
// reference run comes out the same) and to the last bit otherwise; nothing in the region
// reads them within a step, and the coupling resets them before the next.
void MultiModel::march(const StepContext& c) {
  const Grid& g = grid_;
  const double band = scene_.interfaces.band_cells * g.hmin();
  const int n0 = g.cells[0], n1 = g.cells[1];
  for (auto& m : mats_) {
    // The band columns [first, last] of each vertex row (first > last: none).
    std::vector<std::array<int, 2>> own(std::size_t(n1 + 1)), cols(std::size_t(n1 + 1));
    // (In threads only on large grids: a comparison per vertex does not pay for waking them.)
#pragma omp parallel for schedule(static) if (std::ptrdiff_t(n0 + 1) * (n1 + 1) >= (std::ptrdiff_t(1) << 17))
    for (int j = 0; j <= n1; ++j) {
      int first = n0 + 1, last = -1;
      for (int i = 0; i <= n0; ++i)
        if (m.phi[g.node(i, j)] < band) first = std::min(first, i), last = i;
      own[std::size_t(j)] = {first, last};
    }
    std::vector<char> rows(std::size_t(n1 + 1), 0);
    for (int j = 0; j <= n1; ++j) {
      rows[std::size_t(j)] = own[std::size_t(j)][0] <= own[std::size_t(j)][1];
      int first = n0 + 1, last = -1;
      for (int r = std::max(j - 1, 0); r <= std::min(j + 1, n1); ++r)
        if (own[std::size_t(r)][0] <= own[std::size_t(r)][1])
          first = std::min(first, own[std::size_t(r)][0]), last = std::max(last, own[std::size_t(r)][1]);
      cols[std::size_t(j)] = {std::max(first - 1, 0), std::min(last + 1, n0)};
    }
    m.solver->set_active_rows(std::move(rows));
    m.solver->set_active_columns(std::move(cols));
    m.solver->set_time(c.t);
    m.solver->set_cycle(c.s.header.cycle);
    try {
      m.solver->advance(c.dt);  // throws RunError naming the point, field and step
    } catch (const RunError& e) {
      throw RunError(std::string(e.what()) + " (" + fallback_report() + ")");
    }
  }
}

std::string MultiModel::fallback_report() const {
  std::string out = "positivity fallbacks so far:";
  for (std::size_t q = 0; q < mats_.size(); ++q)
    out += (q ? ", " : " ") + mats_[q].name + " " + std::to_string(mats_[q].solver->fallbacks());
  return out;
}

std::vector<MaterialBudget> MultiModel::budgets() const { return multimaterial::budgets(grid_, mats_); }

void MultiModel::step(RunState& s, double t, double dt) {
  StepContext c{s, t, dt};
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    stages_[k].run(c);
    stage_seconds_[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

std::shared_ptr<MultiModel> multi_model(const RunState& s) { return std::dynamic_pointer_cast<MultiModel>(s.model); }

}  // namespace crater::multimaterial
