#pragma once
// Hydro mode: the flow of one material over the whole grid, advanced by the CE/SE solver
// (solve/cese). The scene's bodies and [ambient] set the initial state; the solver's
// arrays are registered as checkpoint fields /fields/materials/<material>/<name>.
#include <memory>
#include <string>

#include "core/run_state.hpp"
#include "solve/cese/solver.hpp"
#include "solve/stepper.hpp"

namespace crater {

class HydroModel final : public ModeModel {
 public:
  explicit HydroModel(const Scene& scene);
  cese::Solver& solver() { return *solver_; }
  const std::string& material() const { return material_; }
  // Registers the solver's arrays in s.registry and keeps this model alive in s.model.
  static std::shared_ptr<HydroModel> attach(RunState& s);
  // The initial state from the bodies (the most-inside body wins at a vertex) and ambient.
  void set_initial(const RunState& s);

 private:
  std::string material_;
  std::unique_ptr<cese::Solver> solver_;
};

// The hydro mode's stepper (solve/hydro_step.cpp).
std::unique_ptr<Stepper> make_hydro_stepper(RunState& s);

// The hydro model of a state (nullptr where the state's mode has none).
std::shared_ptr<HydroModel> hydro_model(const RunState& s);

}  // namespace crater
