#include "solve/multimaterial/multimaterial_step.hpp"

#include <cstdio>
#include <string>

#include "core/errors.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"

namespace crater::multimaterial {

namespace {

class MultiStepper : public Stepper {
 public:
  MultiStepper(RunState& s, std::shared_ptr<MultiModel> m)
      : model_(std::move(m)), cfl_(s.scene.solver.cfl) {
    for (auto& mat : model_->materials()) {
      mat.solver->set_time(s.header.time);
      mat.solver->set_cycle(s.header.cycle);
    }
    // The state was just read from (or written as) a checkpoint: the outflow totals go on
    // from its last budget row, and the next step starts a new budget log, as it does
    // after every checkpoint of an uninterrupted run.
    model_->resume_outflow();
    model_->log().flushed = true;
    model_->crack_log().flushed = true;
  }
  double stable_dt(double) const override { return model_->stable_dt(cfl_); }
  std::string fastest_signal() const override { return model_->fastest_signal(); }
  void advance(RunState& s, double t, double dt) override { model_->step(s, t, dt); }
  void fill_fields(RunState& s, double) const override {
    model_->project(s, true);
    model_->log().flushed = true;
    model_->crack_log().flushed = true;
  }
  std::string norm(const RunState& s) const override {
    std::string out;
    const auto b = model_->budgets();
    char buf[160];
    std::snprintf(buf, sizeof buf, "mass %.9e  energy %.9e  kinetic %.6e  contact/free ghosts %ld/%ld",
                  b.back().mass, b.back().energy, b.back().kinetic, model_->contact_vertices(),
                  model_->free_vertices());
    out = buf;
    if (model_->repaired_ghosts() > 0 || model_->acoustic_fallbacks() > 0) {
      std::snprintf(buf, sizeof buf, "  repaired ghosts %ld, acoustic fallbacks %ld", model_->repaired_ghosts(),
                    model_->acoustic_fallbacks());
      out += buf;
    }
    if (const auto* k = model_->cracks()) {
      const auto& c = k->totals();
      std::snprintf(buf, sizeof buf, "  cracks %ld (%.0f loops, %.0f joined; handed over %.3e kg)", k->cracks(s.fronts),
                    c.nucleated, c.joined, c.mass_handed);
      out += buf;
    }
    if (const auto* c = model_->correction()) {
      std::snprintf(buf, sizeof buf, "  correction held back: mass %.3e energy %.3e", c->held_mass(), c->held_energy());
      out += buf;
    }
    return out;
  }
  void set_output_folder(const std::string& folder) override { model_->set_output_folder(folder); }
  std::string describe() const override {
    const InterfaceSpec& f = model_->scene().interfaces;
    std::string out = "  materials:";
    for (const auto& m : model_->materials()) {
      const std::string eo = materials::eos_options(m.models);
      out += " " + m.name + " (" + m.physics->name() + (eo.empty() ? "" : "; EOS " + eo) + ")";
    }
    char buf[384];
    std::snprintf(buf, sizeof buf, "\n  interfaces: coupling %s, band %.3g cells, friction %.3g, separation %s, free surface %s, "
                  "free-surface velocity %s, Riemann problem %s, correction %s%s%s", f.coupling.c_str(), f.band_cells,
                  f.friction, f.separation ? "on" : "off", f.free_surface.c_str(), f.free_surface_velocity.c_str(),
                  f.riemann.c_str(), f.correction.c_str(), f.correction == "none" ? "" : " over band ",
                  f.correction == "none" ? "" : f.correction_band.c_str());
    out += buf;
    const CrackSpec& cs = model_->scene().cracks;
    if (cs.enabled) {
      std::snprintf(buf, sizeof buf, "\n  cracks: on, loops of radius %.3g cells around failed vertices, joined within %.3g cells",
                    cs.nucleation_radius_cells, cs.merge_distance_cells);
      out += buf;
    }
    out += "\n  step:";
    const auto names = model_->stage_names();
    for (std::size_t k = 0; k < names.size(); ++k) out += (k ? ", " : " ") + names[k];
    return out + "\n";
  }
  // Interface tracking (the paper's measure: the fronts' velocity, motion and level sets)
  // and crack handling (the stage "cracks"; crack markers move with the front motion).
  std::vector<std::pair<std::string, double>> cost_groups() const override {
    const auto names = model_->stage_names();
    const auto& sec = model_->stage_seconds();
    double tracking = 0.0, cracks = 0.0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == "front velocity" || names[k] == "front motion" || names[k].rfind("level sets", 0) == 0)
        tracking += sec[k];
      if (names[k] == "cracks") cracks += sec[k];
    }
    return {{"interface_tracking_s", tracking}, {"crack_s", cracks}};
  }
  // The share of the step in each stage and in the step size before it (the serial
  // stages show up here), with the seconds of each.
  std::string stage_report() const override {
    auto names = model_->stage_names();
    auto sec = model_->stage_seconds();
    names.push_back("time step");
    sec.push_back(model_->stable_dt_seconds());
    double total = 0;
    for (double x : sec) total += x;
    std::string out = "  stages:";
    char buf[200];
    for (std::size_t k = 0; k < names.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%s %s %.1f %% (%.3f s)", k ? "," : "", names[k].c_str(),
                    total > 0 ? 100.0 * sec[k] / total : 0.0, sec[k]);
      out += buf;
    }
    return out + "\n  " + model_->fallback_report() + "\n";
  }

 private:
  std::shared_ptr<MultiModel> model_;
  double cfl_;
};

}  // namespace

std::unique_ptr<Stepper> make_multimaterial_stepper(RunState& s) {
  auto m = multi_model(s);
  if (!m) throw RunError(s.scene.path + ": multimaterial scene loaded without its model fields (attach_mode)");
  return std::make_unique<MultiStepper>(s, m);
}

}  // namespace crater::multimaterial
