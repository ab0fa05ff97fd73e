#pragma once
// The state every stage shares: the scene, the grid, the fields the scene requires and the
// marker fronts. crater-pre builds it, crater-solve advances it, crater-post reads it.
// The registry lists exactly the fields this scene needs ("model only what a scene
// requires"): a kinematic scene carries level sets and the prescribed velocity only.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/fields.hpp"
#include "core/front.hpp"
#include "core/grid.hpp"
#include "core/scene.hpp"

namespace crater {

// The prescribed velocity at the grid nodes (kinematic scenes).
struct NodeVelocity {
  std::vector<double> u, v;
};

// What a scene's mode keeps alive with the state: its solver model, whose arrays the
// registry points at (solve/modes.hpp attaches it; solve/hydro_model.hpp and
// solve/multimaterial/multimaterial_model.hpp are the two).
class ModeModel {
 public:
  virtual ~ModeModel() = default;
};

// The registry points at arrays this state owns; they all live on the heap (inside
// containers or behind pointers), so moving a RunState keeps the pointers valid. Copying
// would alias them, so it is not allowed.
struct RunState {
  RunState() = default;
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;
  RunState(RunState&&) = default;
  RunState& operator=(RunState&&) = default;

  Scene scene;
  CheckpointHeader header;
  std::vector<Front> fronts;                   // one or more per body
  std::vector<std::vector<double>> levelsets;  // one per body, scene order
  std::unique_ptr<NodeVelocity> velocity;      // kinematic scenes only
  FieldRegistry registry;
  // The mode's solver model when it owns registered arrays (hydro: a HydroModel); kept
  // here so that the registry's pointers stay valid as long as the state.
  std::shared_ptr<ModeModel> model;

  const Grid& grid() const { return scene.grid; }
};

// Registers the fields of the scene's mode beyond core's own (solve/modes.hpp: attach_mode).
using ModelFields = std::function<void(RunState&)>;

// Builds the registry of core's own fields (the bodies' level sets). Call once, after the
// scene is set; the mode's fields follow (ModelFields).
void register_fields(RunState& s);

// Reads a checkpoint: header, embedded scene (re-validated), every registered field and
// the fronts. Throws InputError.
RunState load_run_state(const std::string& path, const ModelFields& model_fields = {});

// Writes a checkpoint of the state (atomic).
void save_run_state(const std::string& path, const RunState& s);

// "<dir>/0007.h5" for output index 7.
std::string checkpoint_name(const std::string& dir, long long index);

}  // namespace crater
