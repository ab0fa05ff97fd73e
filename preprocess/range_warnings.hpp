#pragma once
// Values of a scene outside the range its material models were made for: they run, but
// what they give is an extrapolation, so crater-pre (and --check) say so, one line each
// (what, the value, the range, where), and go on (warnings, not errors):
//   * a body's temperature above its material's melt_temperature (the solid models have
//     no melt: Johnson-Cook's strength falls to zero, the EOS stays the solid's);
//   * a body's temperature below the Johnson-Cook reference_temperature (the thermal
//     softening is fitted from there up; below it the model holds the room-temperature
//     strength);
//   * a body's speed beyond the EOS's calibration: the particle velocity an impact can
//     drive is at most the body's speed (on a rigid wall), and the EOS fits here are
//     taken as calibrated for particle velocities up to their bulk sound speed: c0 of a
//     linear Us-up Mie-Gruneisen fit, sqrt(K1/rho0) of a polynomial EOS. A chosen bound of
//     the order of the shock data such fits come from; data/materials.toml holds no
//     calibration range of its own.
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace crater {

// The warnings of a hydro or multimaterial scene (none for kinematic scenes), each
// headed by the scene's file.
std::vector<std::string> range_warnings(const Scene& scene);

}  // namespace crater
