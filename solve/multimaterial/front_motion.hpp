#pragma once
// Stage "front motion": each material's fronts move with that material's node velocity,
// real inside its region and ghost (= the interface velocity u* of the Riemann problem)
// in its band, averaged over the step. Fronts in contact thus share u*; after separation
// each moves with its own free-surface velocity. Fronts of different bodies are separate
// marker sets and are never merged.
//
// At a free surface fronts move with the interior velocity extrapolated along the normal
// by a parabola through three probes ([interfaces] free_surface_velocity = "extrapolated",
// the default; "ghost" takes the mirror ghost's own velocity, which lost 2.1 % of the
// mass on the coarse Taylor cylinder at 20 x 52, against 0.52 % with a straight line and
// 0.19 % with the parabola). On the axis and on walls the normal velocity of the fronts
// is zero, and markers on a wall stay on it.
//
// A crack's markers move with the material on their own face: the velocity probed one cell
// along the loop's outward normal, inside the material (advance_crack). Both faces of a
// crack thinner than two cells see the same ghost vertices between them, so a velocity
// interpolated from the vertices moved both with the mean of the two and the crack
// never opened.
#include <memory>
#include <vector>

#include "core/front.hpp"
#include "core/scene.hpp"
#include "solve/interfaces/front_tracker.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

class FrontMotion {
 public:
  FrontMotion(const Scene& scene, const Grid& grid, const SideRules& sides);
  // The node velocities at the start of the step (after the coupling's fill).
  void start(const std::vector<Material>& mats);
  // Moves the fronts over [t, t + dt] with the mean of the start and end velocities, and
  // keeps the markers in the grid and on the walls. Throws RunError on a non-finite marker.
  void advance(std::vector<Front>& fronts, const std::vector<Material>& mats, double t, double dt);
  // Node velocity that moves material m's fronts; ghost nodes filled by the side rules.
  void node_velocity(const Material& m, std::vector<double>& u, std::vector<double>& v) const;

 private:
  void keep_in_grid(std::vector<Front>& fronts, double t_end) const;
  void advance_crack(Front& f, const Material& m, double dt) const;

  Grid grid_;
  SideRules sides_;
  std::vector<std::string> body_names_;
  double band_cells_;
  bool extrapolate_;
  std::unique_ptr<FrontTracker> tracker_;
  std::vector<std::vector<double>> u0_, v0_;
};

}  // namespace crater::multimaterial
