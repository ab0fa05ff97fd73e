// The hydro mode's stepper (solve/modes.cpp lists it).
#include <cstdio>

#include "core/errors.hpp"
#include "solve/hydro_model.hpp"
#include "solve/stepper.hpp"

namespace crater {

namespace {

class HydroStepper : public Stepper {
 public:
  HydroStepper(RunState& s, std::shared_ptr<HydroModel> m) : model_(std::move(m)), cfl_(s.scene.solver.cfl) {
    model_->solver().set_time(s.header.time);
    model_->solver().set_cycle(s.header.cycle);
  }
  double stable_dt(double) const override { return model_->solver().stable_dt(cfl_); }
  void advance(RunState&, double t, double dt) override {
    model_->solver().set_time(t);
    model_->solver().advance(dt);  // throws RunError naming cell, field and step
  }
  // The registry points at the solver's own arrays: nothing to copy.
  void fill_fields(RunState&, double) const override {}
  std::string fastest_signal() const override {
    const cese::Solver& s = model_->solver();
    int i, j;
    const double v = s.fastest_vertex(nullptr, 0.0, i, j);
    if (i < 0) return "no vertex";
    char buf[64];
    std::snprintf(buf, sizeof buf, "a signal speed of %.3e m/s at ", v);
    return buf + s.vertex_text(i, j);
  }
  std::string norm(const RunState&) const override {
    const cese::Solver& s = model_->solver();
    const int energy = s.physics().components() > 3 ? 3 : 0;
    char buf[96];
    std::snprintf(buf, sizeof buf, "mass %.12e  energy %.12e", s.integral(0), s.integral(energy));
    return buf;
  }

 private:
  std::shared_ptr<HydroModel> model_;
  double cfl_;
};

}  // namespace

std::unique_ptr<Stepper> make_hydro_stepper(RunState& s) {
  if (auto m = hydro_model(s)) return std::make_unique<HydroStepper>(s, m);
  throw RunError(s.scene.path + ": hydro scene loaded without its model fields (attach_mode)");
}

}  // namespace crater
