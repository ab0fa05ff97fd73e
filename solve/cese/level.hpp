#pragma once
// One family of CE/SE solution points (vertices or centres): U, U_x, U_y per component.
#include <cstddef>
#include <vector>

namespace crater::cese {

// U[c][p], Ux[c][p], Uy[c][p], p a padded grid index (Grid::node or Grid::cell).
struct Level {
  std::vector<std::vector<double>> U, Ux, Uy;
  void resize(int ncomp, std::size_t npoints);
};

}  // namespace crater::cese
