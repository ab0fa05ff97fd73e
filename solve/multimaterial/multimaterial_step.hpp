#pragma once
// The multimaterial mode's Stepper (solve/stepper.hpp); solve/modes.cpp lists it.
#include <memory>

#include "core/run_state.hpp"
#include "solve/stepper.hpp"

namespace crater::multimaterial {

std::unique_ptr<Stepper> make_multimaterial_stepper(RunState& s);

}  // namespace crater::multimaterial
