#include "solve/modes.hpp"

#include "core/errors.hpp"
#include "solve/hydro_model.hpp"
#include "solve/kinematic_step.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"
#include "solve/multimaterial/multimaterial_step.hpp"

namespace crater {

namespace {

// Kinematic: the prescribed velocity at the nodes (sampled for each output).
void attach_kinematic(RunState& s) {
  s.velocity = std::make_unique<NodeVelocity>();
  s.registry.add("kinematics/u", Location::node, s.velocity->u, s.grid());
  s.registry.add("kinematics/v", Location::node, s.velocity->v, s.grid());
}

std::vector<ModeSolver> hydro_solvers(const RunState& s) {
  auto m = hydro_model(s);
  if (!m) return {};
  return {{m->material(), &m->solver()}};
}

std::vector<ModeSolver> multimaterial_solvers(const RunState& s) {
  std::vector<ModeSolver> out;
  if (auto m = multimaterial::multi_model(s))
    for (const auto& mat : m->materials()) out.push_back({mat.name, mat.solver.get()});
  return out;
}

}  // namespace

const std::vector<Mode>& modes() {
  static const std::vector<Mode> table = {
      {"kinematic", "fronts moved by a prescribed velocity field ([kinematics]); no hydrodynamics",
       attach_kinematic, [](RunState& s) { KinematicStepper(s.scene).fill_fields(s, 0.0); },
       [](RunState& s) -> std::unique_ptr<Stepper> { return std::make_unique<KinematicStepper>(s.scene); },
       {"fronts"}, false, nullptr,
       // make translate, 200 x 200 (solve_log.jsonl)
       4.1e7, "make translate at 200 x 200"},
      {"hydro", "one material's flow over the whole grid (CE/SE), [ambient] around the bodies",
       [](RunState& s) { HydroModel::attach(s); }, [](RunState& s) { hydro_model(s)->set_initial(s); },
       make_hydro_stepper, {"hydro"}, false, hydro_solvers,
       // bench-cese's CE/SE Euler kernel (an elastic-plastic solid costs up to 13 times more)
       1.0e7, "bench-cese, Euler gas"},
      {"multimaterial", "one CE/SE solver per material, coupled at the tracked fronts; void elsewhere",
       [](RunState& s) { multimaterial::MultiModel::attach(s); },
       [](RunState& s) { multimaterial::multi_model(s)->set_initial(s); }, multimaterial::make_multimaterial_stepper,
       {"fronts", "materials"}, true, multimaterial_solvers,
       // make taylor, copper at 80 x 208 (solve_log.jsonl), one material
       5.7e5, "make taylor at 80 x 208, copper, per material"},
  };
  return table;
}

const Mode& mode_of(const Scene& scene) {
  for (const auto& m : modes())
    if (m.name == scene.solver.mode) return m;
  std::string names;
  for (const auto& m : modes()) names += (names.empty() ? "" : ", ") + m.name;
  throw InputError(scene.path + ": solver.mode: '" + scene.solver.mode + "' is none of the modes (" + names + ")");
}

void attach_mode(RunState& s) { mode_of(s.scene).attach(s); }

void set_initial_state(RunState& s) {
  const Mode& m = mode_of(s.scene);
  m.attach(s);
  m.initial(s);
}

std::unique_ptr<Stepper> make_stepper(RunState& s) { return mode_of(s.scene).stepper(s); }

std::vector<ModeSolver> mode_solvers(const RunState& s) {
  const Mode& m = mode_of(s.scene);
  return m.solvers ? m.solvers(s) : std::vector<ModeSolver>{};
}

}  // namespace crater
