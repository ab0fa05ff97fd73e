#pragma once
// Multimaterial mode: every material of the scene has its own CE/SE solver over the whole
// grid ("model only what a scene requires": a material's arrays exist only if a body is
// made of it), its own region (phi_m < 0, the level set projected from the fronts of its
// bodies) and void where no body is. A step is a list of named stages, each a unit of
// its own (the order is the list built in the constructor, echoed by stage_names()):
//
//   level sets      level_sets.hpp    vertex level sets from the fronts (after a restart)
//   coupling        coupling.hpp      ghost states outside each region ([interfaces] coupling;
//                                     today the modified ghost fluid, ghost_fluid.cpp)
//   front velocity  front_motion.hpp  the node velocities at the start of the step
//   march           (here)            every material's solver over the rows it occupies,
//                   boundary_outflow.hpp  with the fluxes through the open sides around it
//   exchange        coupling.hpp      what a conservative coupling corrects after the march
//   front motion    front_motion.hpp  the fronts moved with the mean node velocity
//   level sets      level_sets.hpp    of the moved fronts
//   cracks          cracks.hpp        loops around failed vertices, joined ([cracks] enabled)
//   budgets         budgets.hpp       one row of the budget log
// with the step diagnostics (diagnostics.hpp, [diagnostics] step_budgets) around them
// when the scene asks for them. What the interfaces gain or lose is measured by make
// energy-probe: energy errors of first order in h whose size depends on where the surface
// lies between two vertex rows (largest when the last vertex inside sits just inside it).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/run_state.hpp"
#include "solve/multimaterial/boundary_outflow.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/conservation_correction.hpp"
#include "solve/multimaterial/coupling.hpp"
#include "solve/multimaterial/cracks.hpp"
#include "solve/multimaterial/diagnostics.hpp"
#include "solve/multimaterial/front_motion.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

class MultiModel final : public ModeModel {
 public:
  explicit MultiModel(const Scene& scene);
  // Registers every material's solver arrays (materials/<m>/<name>) and the budget log,
  // and keeps the model alive in s.model.
  static std::shared_ptr<MultiModel> attach(RunState& s);
  // Initial state from the bodies (crater-pre).
  void set_initial(RunState& s);

  // Level sets of every material at the vertices, from the fronts; with cells, the
  // bodies' cell level sets of the checkpoint as well.
  void project(RunState& s, bool cells);
  double stable_dt(double cfl) const;
  // The vertex of the fastest signal over every material's region and band: material,
  // vertex, position, speed, density and velocity (the message of a collapsed step).
  std::string fastest_signal() const;
  // One step: the stages above, in order.
  void step(RunState& s, double t, double dt);
  // The stages of a step, in order.
  std::vector<std::string> stage_names() const;
  // Wall time spent in each stage since the model was made (seconds, stage_names order).
  const std::vector<double>& stage_seconds() const { return stage_seconds_; }
  // Wall time spent in stable_dt (the driver's step size, outside the stages).
  double stable_dt_seconds() const { return stable_dt_seconds_; }
  // Where [diagnostics] files go (crater-solve's output folder).
  void set_output_folder(const std::string& folder);

  const Scene& scene() const { return scene_; }
  std::vector<MaterialBudget> budgets() const;  // per material, then the total
  const std::vector<Material>& materials() const { return mats_; }
  std::vector<Material>& materials() { return mats_; }
  BudgetLog& log() { return log_; }
  // Continues the outflow totals from the last row of the log read from a checkpoint.
  void resume_outflow();
  const BudgetLog& log() const { return log_; }
  // "positivity fallbacks so far: <material> <n>, ...": the solution elements each
  // material's solver reduced to constants since the model was made (a diagnostic; a
  // restart counts from zero), said at the end of a run and in a march's failure.
  std::string fallback_report() const;
  // Ghost vertices of the last coupling fill: in contact / free.
  long contact_vertices() const { return counts_.contact; }
  long free_vertices() const { return counts_.free; }
  // Since the start of this run: ghosts repaired, nonlinear problems left acoustic.
  long repaired_ghosts() const { return repaired_; }
  long acoustic_fallbacks() const { return acoustic_; }
  const ConservationCorrection* correction() const { return correction_.get(); }
  // Crack growth ([cracks] enabled), or null; its log (/series/multimaterial/cracks).
  const Cracks* cracks() const { return cracks_.get(); }
  BudgetLog& crack_log() { return crack_log_; }
  std::vector<std::string> budget_columns() const { return multimaterial::budget_columns(mats_); }

 private:
  // What the stages of one step share.
  struct StepContext {
    RunState& s;
    double t, dt;
  };
  struct Stage {
    std::string name;
    std::function<void(StepContext&)> run;
  };
  void build_stages();
  void fill();
  void march(const StepContext& c);

  Scene scene_;  // a copy: RunState may move
  Grid grid_;
  SideRules sides_;
  std::vector<Material> mats_;
  LevelSets level_sets_;
  std::unique_ptr<InterfaceCoupling> coupling_;
  FrontMotion motion_;
  BoundaryOutflow outflow_;
  std::unique_ptr<StepDiagnostics> diagnostics_;  // null unless the scene asks
  BudgetLog log_;
  std::unique_ptr<ConservationCorrection> correction_;  // null unless the scene asks
  std::unique_ptr<Cracks> cracks_;                      // null unless the scene asks
  BudgetLog crack_log_;                                 // one row per step of cracks_->totals()
  std::vector<std::array<double, 5>> outflow_start_;
  std::vector<std::array<double, 5>> wall_start_;  // the walls' totals at the step's start
  CouplingCounts counts_;
  long repaired_ = 0, acoustic_ = 0;
  bool phi_valid_ = false;  // vertex level sets match the fronts (set after a step)
  std::vector<Stage> stages_;
  std::vector<double> stage_seconds_;
  mutable double stable_dt_seconds_ = 0.0;
};

std::shared_ptr<MultiModel> multi_model(const RunState& s);

}  // namespace crater::multimaterial
