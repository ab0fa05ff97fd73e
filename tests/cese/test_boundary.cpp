// The ghost centres of the physical sides (boundary.hpp), checked against the image rule
// each kind stands for: a slip wall reflects the state across its face (the normal
// momentum and the normal derivative flip), a clamped wall rotates it (both momenta flip;
// the normal derivative flips relative to the component).
#include <gtest/gtest.h>

#include <random>

#include "helpers.hpp"
#include "solve/cese/boundary.hpp"

namespace crater {
namespace {

using cese::Boundary;

// Fills the interior of a 6 x 5 grid with random values, the ghosts of side `side` by its
// rule, and checks every ghost of its two layers against sign(c) times its image (with the
// normal derivative's extra flip).
void check_ghosts(Boundary kind, int side, const int sign[4]) {
  Grid g = test::square(6);
  g.cells = {6, 5};
  auto physics = make_ideal_gas(1.4);
  cese::Boundaries sides = test::all_sides(Boundary::outflow);
  sides[std::size_t(side)].kind = kind;
  cese::BoundaryFill fill(g, physics, sides);
  cese::Level L;
  L.resize(4, g.cell_count());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int c = 0; c < 4; ++c)
    for (std::size_t p = 0; p < g.cell_count(); ++p) L.U[c][p] = d(rng), L.Ux[c][p] = d(rng), L.Uy[c][p] = d(rng);
  const int axis = side / 2, n = g.cells[axis], along = g.cells[1 - axis];
  const bool lower = side % 2 == 0;
  for (int k = 1; k <= 2; ++k)
    for (int pos = 0; pos < along; ++pos) {
      fill.fill(L, side, k, pos);
      const int gi = lower ? -k : n - 1 + k, si = lower ? k - 1 : n - k;
      const std::size_t pg = axis == 0 ? g.cell(gi, pos) : g.cell(pos, gi);
      const std::size_t ps = axis == 0 ? g.cell(si, pos) : g.cell(pos, si);
      for (int c = 0; c < 4; ++c) {
        const double normal_flip = -1.0;
        EXPECT_EQ(L.U[c][pg], sign[c] * L.U[c][ps]) << "U" << c << " layer " << k << " at " << pos;
        const double fx = axis == 0 ? normal_flip : 1.0, fy = axis == 1 ? normal_flip : 1.0;
        EXPECT_EQ(L.Ux[c][pg], fx * sign[c] * L.Ux[c][ps]) << "Ux" << c << " layer " << k << " at " << pos;
        EXPECT_EQ(L.Uy[c][pg], fy * sign[c] * L.Uy[c][ps]) << "Uy" << c << " layer " << k << " at " << pos;
      }
    }
}

TEST(Boundary, SlipWallReflectsTheNormalMomentum) {
  const int x_side[4] = {1, -1, 1, 1}, y_side[4] = {1, 1, -1, 1};
  check_ghosts(Boundary::slip_wall, 1, x_side);
  check_ghosts(Boundary::slip_wall, 2, y_side);
}

TEST(Boundary, ClampedWallFlipsBothMomenta) {
  const int both[4] = {1, -1, -1, 1};
  for (int side = 0; side < 4; ++side) check_ghosts(Boundary::clamped_wall, side, both);
}

}  // namespace
}  // namespace crater
