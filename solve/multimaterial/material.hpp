#pragma once
// One material of a multimaterial scene: its physics (and the interface view of it that
// the couplings use), its CE/SE solver over the whole grid, its bodies and its region
// (phi < 0, the level set projected from the fronts of its bodies).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "solve/cese/solver.hpp"
#include "solve/materials/registry.hpp"
#include "solve/physics/interface_physics.hpp"

namespace crater::multimaterial {

struct Material {
  std::string name;
  materials::MaterialModels models;
  std::shared_ptr<const Physics> physics;
  std::unique_ptr<const InterfacePhysics> iface;  // what a coupling may ask of it
  std::unique_ptr<cese::Solver> solver;
  std::vector<int> bodies;        // indices of the scene's bodies made of it
  std::vector<double> phi;        // level set at the vertices (padded node layout)
  std::vector<std::string> primitive_names;
  std::vector<double> dormant;    // primitive state beyond the band (at rest, reference state)
  std::vector<char> free_ghost;   // vertices of the band filled as a free surface (last fill)
};

// The materials of the scene's bodies, in the order their first body appears, each with
// its solver (the scene's [scheme] and boundaries). Throws InputError naming the scene.
std::vector<Material> build_materials(const Scene& scene, const Grid& grid);

// How the multimaterial units treat each side (x-lower, x-upper, y-lower, y-upper), from
// the solver's boundary kinds (solve/cese/options.hpp).
struct SideRules {
  std::array<bool, 4> wall{};    // a rigid wall: markers stay on it, a face on it is no interface
  std::array<bool, 4> mirror{};  // a wall or the axis: zero normal velocity, mirror ghosts
  std::array<bool, 4> open{};    // outflow: a body on it continues beyond the grid
  std::array<bool, 4> clamped{}; // a clamped wall: the tangential velocity vanishes too
  static SideRules of(const cese::Boundaries& bc);
};

}  // namespace crater::multimaterial
