#pragma once
// The one table of the scene's modes ([solver] mode). Each row says what the mode is for
// every stage: the fields its model carries in a checkpoint (attach), its initial state
// (crater-pre), its stepper (crater-solve) and the metric families crater-post gives every
// run of it (postprocess/mode_metrics.hpp implements them by name). Every stage asks this
// table; no other code compares mode names. A new mode is one row here and one model.
#include <memory>
#include <string>
#include <vector>

#include "core/run_state.hpp"
#include "solve/stepper.hpp"

namespace crater {

namespace cese { class Solver; }

// One CE/SE solver of a mode's model and the material it marches.
struct ModeSolver {
  std::string material;
  const cese::Solver* solver;
};

struct Mode {
  std::string name;
  std::string summary;
  // Registers the fields of the mode's model in s.registry (after core's level sets) and
  // keeps the model alive in s.model.
  void (*attach)(RunState& s);
  // The initial state from the scene's bodies, once their fronts and level sets are built.
  void (*initial)(RunState& s);
  std::unique_ptr<Stepper> (*stepper)(RunState& s);
  // crater-post's metric families for every run of this mode, in order.
  std::vector<std::string> post;
  // Whether crater-post's case metrics (--metrics NAME, --reference) apply.
  bool case_metrics = false;
  // The CE/SE solvers of the attached model, one per material (none for kinematic scenes):
  // crater-pre's resource estimate reads their vertex and centre levels.
  std::vector<ModeSolver> (*solvers)(const RunState& s) = nullptr;
  // Cell updates per second on 1 thread (grid cells x steps / wall, per solver where the
  // mode has several), measured in this project, and where: crater-pre's wall-time projection.
  double cells_per_s = 0;
  const char* cells_per_s_source = "";
};

const std::vector<Mode>& modes();
// The row of the scene's mode. Throws InputError for a name the table lacks (the scene
// parser admits only the table's names, so this is a program error in practice).
const Mode& mode_of(const Scene& scene);

// load_run_state's ModelFields: the mode's attach.
void attach_mode(RunState& s);
// crater-pre: attach, then the initial state.
void set_initial_state(RunState& s);
std::unique_ptr<Stepper> make_stepper(RunState& s);
// The mode's solvers of an attached state (Mode::solvers).
std::vector<ModeSolver> mode_solvers(const RunState& s);

}  // namespace crater
