#pragma once
// Stage "diagnostics" ([diagnostics] step_budgets = true): per step and material the
// budget changes of the coupling's fill (state changed, level set fixed), of the CE/SE
// march (level set fixed) and of the front motion (state fixed), sharp and smoothed, with
// the front polygon's r-weighted volume, the whole-grid integrals of the solver and the
// sharp front motion split into vertices entering and leaving the region. Written to
// step_budgets.csv beside the checkpoints crater-solve writes. The step calls the four
// hooks around its stages when the scene asks for them, and costs nothing otherwise.
#include <cstdio>
#include <string>
#include <vector>

#include "core/front.hpp"
#include "core/scene.hpp"
#include "solve/multimaterial/budgets.hpp"

namespace crater::multimaterial {

class StepDiagnostics {
 public:
  StepDiagnostics(const Scene& scene, const Grid& grid);
  ~StepDiagnostics();
  StepDiagnostics(const StepDiagnostics&) = delete;
  StepDiagnostics& operator=(const StepDiagnostics&) = delete;
  // The folder step_budgets.csv goes to (crater-solve's output folder).
  void set_folder(const std::string& folder) { folder_ = folder; }

  void before_coupling(const std::vector<Material>& mats);
  void after_coupling(const std::vector<Material>& mats);
  void after_march(const std::vector<Material>& mats);
  void after_step(const std::vector<Material>& mats, const std::vector<Front>& fronts, double t_end);

 private:
  Grid grid_;
  std::vector<std::string> body_names_;
  std::string folder_ = ".";
  std::FILE* out_ = nullptr;
  std::vector<MaterialBudget> pre_, fill_, adv_, pre_s_, fill_s_, adv_s_;
  std::vector<std::vector<double>> phi_old_;
  std::vector<double> mass_all_, energy_all_;
};

}  // namespace crater::multimaterial
