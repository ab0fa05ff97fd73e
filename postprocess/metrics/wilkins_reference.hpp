#pragma once
// The exact reference of the free-face Wilkins case (crater-post --metrics wilkins-free):
// the symmetric impact as a piston at half the impact speed into the target's material
// (solve/exact/ep_piston.hpp), and the arrival of the release from the flyer's free face
// from the wave speeds of the exact states.
#include <string>

#include "core/json.hpp"
#include "core/scene.hpp"
#include "solve/exact/ep_piston.hpp"

namespace crater {

struct WilkinsExact {
  exact::EpMaterial mat;
  exact::EpPiston piston;
  double flyer_thickness;
};

// The head of the release in Lagrangian coordinates: speeds, the times of its passage.
struct ReleaseHead {
  double De, Wp, c1, c2, t1, tm, ta, station;
};

constexpr double kWilkinsStationDepth = 3e-3;  // Lagrangian station: 3 mm below the interface

const BodySpec& wilkins_body(const Scene& scene, const std::string& name);
WilkinsExact wilkins_exact(const Scene& scene);
ReleaseHead release_head(const WilkinsExact& ex);
// summary "reference": the exact two-wave states, the impedance match, the release head
// and the acoustic free-surface figures.
Json wilkins_free_reference(const Scene& scene);

}  // namespace crater
