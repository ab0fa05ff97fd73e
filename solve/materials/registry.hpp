#pragma once
// From a scene material to its Physics. The material's merged TOML (MaterialSpec::text:
// the library entry of data/materials.toml overridden by the scene) names its models:
//   [eos]      model = mie_gruneisen | polynomial | ideal_gas
//   [strength] model = none | perfectly_plastic | linear_hardening | johnson_cook |
//                      johnson_cook_power
//   [damage]   model = cumulative | void_growth
//              (void_growth, damage/void_growth.hpp, is modelled only with enabled = true:
//              off, the name is kept for reports and the material runs dense, as before)
// Each name is found in a registry (name -> factory); the factory reads and checks its own
// parameters. The state layout follows from what the models read: no strength -> a fluid
// of 4 components; strength -> + the deviator; eps_p, T only where the yield stress
// depends on them (or, for T, where the damage model reads it); D only with a damage model,
// xi only with void growth enabled.
#include <memory>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "solve/materials/damage/damage.hpp"
#include "solve/materials/damage/void_growth.hpp"
#include "solve/materials/solid.hpp"
#include "solve/materials/strength/strength.hpp"
#include "solve/physics/physics.hpp"

namespace crater::materials {

struct PhysicsRequest {
  ReturnDerivatives derivatives = ReturnDerivatives::scale;
  bool plastic_strain = false;  // carry eps_p even where the yield stress ignores it
  bool temperature = false;     // carry T even where the yield stress ignores it
};

// The models of one material, parsed and checked, before they are put together.
struct MaterialModels {
  std::string name;
  double density = 0.0;
  std::string eos;                        // registry name
  std::string eos_text;                   // its TOML table, read by make_physics
  std::string damage;                     // named damage model or ""
  std::shared_ptr<const Damage> damage_model;  // cumulative damage, or null
  std::shared_ptr<const VoidGrowth> void_model;  // enabled void growth, or null
  std::string strength = "none";
  std::shared_ptr<const Strength> yield;  // null for "none"
  SolidConstants constants;
  Layout layout;
};

MaterialModels parse_material_models(const std::string& name, const std::string& toml_text,
                                     const PhysicsRequest& req = {});
std::shared_ptr<const Physics> make_physics(const MaterialModels& m);
// The EOS's effective options beyond its constants, for the run's echo: "expansion bounded,
// tensile limit 2e+09 Pa" for a Mie-Gruneisen EOS, "tensile limit ..." for a polynomial one
// that has it, "" otherwise.
std::string eos_options(const MaterialModels& m);

// The integrator's entry point: a scene material to its Physics.
std::shared_ptr<const Physics> make_material_physics(const MaterialSpec& m,
                                                     const PhysicsRequest& req = {});
// The TOML text of a library entry of data/materials.toml (for tests and verification).
std::string library_material_text(const std::string& entry);

std::vector<std::string> eos_model_names();
std::vector<std::string> strength_model_names();
std::vector<std::string> damage_model_names();

}  // namespace crater::materials
