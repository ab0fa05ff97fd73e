#pragma once
// Stage "level sets": the signed distance of every body's fronts at the vertices, and
// each material's level set as the union (minimum) over its bodies. A function of the
// fronts only, so a restart recomputes exactly what an uninterrupted run reuses.
#include <vector>

#include "core/front.hpp"
#include "core/scene.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

class LevelSets {
 public:
  LevelSets(const Scene& scene, const Grid& grid, const SideRules& sides);
  // The vertex level set of every body and of every material.
  void project(const std::vector<Front>& fronts, std::vector<Material>& mats);
  // The bodies' cell level sets (the checkpoint's "levelset" fields), scene order.
  void cells(const std::vector<Front>& fronts, std::vector<std::vector<double>>& out) const;
  // Body b's vertex level set of the last project().
  const std::vector<double>& body(int b) const { return body_phi_[std::size_t(b)]; }

 private:
  std::vector<std::string> body_names_;
  Grid grid_;
  SideRules sides_;
  double band_cells_;
  std::vector<std::vector<double>> body_phi_;
};

}  // namespace crater::multimaterial
