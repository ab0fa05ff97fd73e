#pragma once
// The interface physics (solve/physics/interface_physics.hpp) of a registry material:
// every layout of solve/materials/layout.hpp, fluids (no deviator) included.
#include <memory>

#include "solve/materials/registry.hpp"
#include "solve/physics/interface_physics.hpp"

namespace crater::materials {

std::unique_ptr<const InterfacePhysics> make_interface_physics(const MaterialModels& models,
                                                                std::shared_ptr<const Physics> physics);

}  // namespace crater::materials
