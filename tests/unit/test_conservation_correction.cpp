// The conservation correction (solve/multimaterial/conservation_correction.hpp) on a
// hand-made step: a warm plate at rest that reaches the open side x_high, whose energy is
// raised at one vertex beside its left face with no flow to account for it. The correction
// must take that defect back out and close the budget; its "inside" band leaves the ghosts
// and the vertices within two cells of the open side alone, "all" changes them too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/levelset.hpp"
#include "core/scene.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/conservation_correction.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/material.hpp"
#include "solve/scheme_setup.hpp"
#include "tests/unit/plate_scene.hpp"

namespace crater::multimaterial {
namespace {

constexpr double kH = test::kPlateCell;

// A 2 x 2 mm planar grid of 0.1 mm cells, every side open; an Al 1100 plate from x = x0 (in
// cells) to the side x = 2 mm, y from 0.5 to 1.5 mm. The box runs a cell past the open side,
// as a body built to the grid's edge does.
struct WarmPlate : test::PlateState {
  explicit WarmPlate(double x0 = 5.0)
      : PlateState(test::plate_scene("correction", "[\"" + std::to_string(0.1 * x0) + " mm\", \"0.5 mm\"]",
                                     "[\"2 mm\", \"1.5 mm\"]"),
                   "correction.toml", test::box_front(x0 * kH, 5 * kH, 21 * kH, 15 * kH, "plate", false)) {
    ls.project(fronts, mats);
    Material& m = mats[0];
    std::vector<double> U(m.dormant.size());
    m.physics->to_conserved(m.dormant.data(), U.data());
    // Warm: 1e5 J/m^3 of internal energy everywhere (about 40 mK; the material stays at rest).
    U[3] += 1e5;
    auto& V = m.solver->vertices();
    for (std::size_t p = 0; p < grid.node_count(); ++p)
      for (int c = 0; c < m.physics->components(); ++c) V.U[c][p] = U[std::size_t(c)];
  }
};

struct Outcome {
  double residual;   // energy after the correction less before the defect (of the budget)
  double held;       // energy the correction held back
  double inside;     // |energy change| of the region's vertices away from the open side
  double ghosts;     // |energy change| of the vertices outside the region
  double open_side;  // |energy change| of the region's vertices within two cells of x_high
};

// The defect: 0.2 % more energy at vertex (si, 10) of the plate, no flow to account for it;
// then one correction with the open side x_high.
Outcome run(WarmPlate& w, bool inside, int si) {
  const Grid& g = w.grid;
  Material& m = w.mats[0];
  const double eps = kHeavisideWidthCells * g.hmin();
  ConservationCorrection corr(g, true, inside, {false, true, false, false});
  corr.start(w.mats);
  const MaterialBudget before = budget_of(g, m, m.phi, eps);
  auto& V = m.solver->vertices();
  const std::vector<double> E0 = V.U[3];
  const std::size_t spot = g.node(si, 10);
  EXPECT_LT(m.phi[spot], 0.0) << "the defect's vertex lies inside the plate";
  V.U[3][spot] *= 1.002;
  ConservationCorrection::StepFlows f;
  f.power = f.force_y = f.mass_out = f.energy_out = f.momentum_y_out = {0.0};
  corr.apply(w.mats, f, 1e-9);
  const MaterialBudget after = budget_of(g, m, m.phi, eps);
  Outcome o{(after.energy - before.energy) / before.energy, corr.held_energy(), 0.0, 0.0, 0.0};
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      const std::size_t p = g.node(i, j);
      if (p == spot) continue;
      const double d = std::fabs(V.U[3][p] - E0[p]);
      if (!(m.phi[p] < 0.0)) o.ghosts += d;
      else if (i > g.cells[0] - 3) o.open_side += d;
      else o.inside += d;
    }
  return o;
}

// The budget closes either way; the region's vertices away from the open side take the
// defect, and the ghosts and the open side's vertices take some of it only with "all".
void expect_placement(bool inside) {
  WarmPlate w;
  const Outcome o = run(w, inside, 6);  // a cell inside the left face
  EXPECT_LT(std::fabs(o.residual), 1e-13);
  EXPECT_GT(o.inside, 0.0);
  if (inside) {
    EXPECT_EQ(o.ghosts, 0.0);
    EXPECT_EQ(o.open_side, 0.0);
  } else {
    EXPECT_GT(o.ghosts, 0.0);
    EXPECT_GT(o.open_side, 0.0);
  }
}

TEST(ConservationCorrection, InsideLeavesGhostsAndTheOpenSideAlone) { expect_placement(true); }

// A strip of plate whose every vertex lies within two cells of the open side (a body on its
// way out through it): "inside" has no other vertex to take the defect, so it takes it there
// rather than hold it back for good.
TEST(ConservationCorrection, InsideUsesTheOpenSideWhenTheBodyHasNoOtherVertex) {
  WarmPlate w(18.5);
  const Outcome o = run(w, true, 19);
  EXPECT_LT(std::fabs(o.residual), 1e-13);
  EXPECT_EQ(o.held, 0.0);
}

TEST(ConservationCorrection, AllChangesGhostsAndTheOpenSideToo) { expect_placement(false); }

}  // namespace
}  // namespace crater::multimaterial
