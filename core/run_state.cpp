#include "core/run_state.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace crater {

void register_fields(RunState& s) {
  const Grid& g = s.scene.grid;
  s.registry = FieldRegistry();
  s.levelsets.assign(s.scene.bodies.size(), {});
  for (std::size_t b = 0; b < s.scene.bodies.size(); ++b)
    s.registry.add("levelset/" + s.scene.bodies[b].name, Location::cell, s.levelsets[b], g);
}

RunState load_run_state(const std::string& path, const ModelFields& model_fields) {
  RunState s;
  Grid stored;
  s.header = read_checkpoint_header(path, &stored);
  try {
    s.scene = parse_scene_text(s.header.scene_text, s.header.scene_path);
  } catch (const InputError& e) {
    throw InputError(path + ": the embedded scene no longer validates: " + e.what());
  }
  const Grid& g = s.scene.grid;
  if (g.cells != stored.cells || g.ghost != stored.ghost || g.geometry != stored.geometry ||
      g.lower != stored.lower || g.upper != stored.upper)
    throw InputError(path + ": /grid does not match the grid of the embedded scene");
  register_fields(s);
  if (model_fields) model_fields(s);
  read_checkpoint_data(path, s.registry, s.fronts);
  return s;
}

void save_run_state(const std::string& path, const RunState& s) {
  write_checkpoint(path, s.header, s.scene.grid, s.registry, s.fronts);
}

std::string checkpoint_name(const std::string& dir, long long index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04lld.h5", index);
  return dir.empty() ? std::string(buf) : dir + "/" + buf;
}

}  // namespace crater
