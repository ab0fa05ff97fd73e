// Crack growth (solve/multimaterial/cracks.hpp) on hand-made states and marker sets: a crack
// that crosses a body cuts its region in two; a band of failed vertices grows one crack
// along its middle row, the rows beside it shielded; a crack grows ahead of its end but not
// beside its faces; what the loops take out is handed to the neighbours exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>

#include "core/levelset.hpp"
#include "core/scene.hpp"
#include "solve/interfaces/crack_loops.hpp"
#include "solve/interfaces/reseed.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/coupling.hpp"
#include "solve/multimaterial/cracks.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/material.hpp"
#include "solve/scheme_setup.hpp"
#include "tests/unit/plate_scene.hpp"

namespace crater::multimaterial {
namespace {

// A 2 x 2 mm planar grid of 0.1 mm cells, an Al 1100 plate with void growth from 0.2 to
// 1.8 mm both ways, at rest.
const std::string kScene = test::plate_scene("cracks", "[\"0.2 mm\", \"0.2 mm\"]", "[\"1.8 mm\", \"1.8 mm\"]",
                                             "[cracks]\nenabled = true\n[materials.al.damage]\nenabled = true\n");

constexpr double kH = test::kPlateCell;
using test::box_front;

struct Plate : test::PlateState {
  int xi = -1;
  Plate() : PlateState(kScene, "cracks.toml", box_front(2 * kH, 2 * kH, 18 * kH, 18 * kH, "plate", false)) {
    Material& m = mats[0];
    for (std::size_t c = 0; c < m.primitive_names.size(); ++c)
      if (m.primitive_names[c] == "xi") xi = int(c);
    for (int j = 0; j <= grid.cells[1]; ++j)
      for (int i = 0; i <= grid.cells[0]; ++i) set(i, j, false);
    ls.project(fronts, mats);
  }
  // The reference state at rest, failed (xi at its critical value 0.3) or not.
  void set(int i, int j, bool failed) {
    Material& m = mats[0];
    std::vector<double> w = m.dormant, U(w.size());
    if (failed) w[std::size_t(xi)] = 0.3;
    m.physics->to_conserved(w.data(), U.data());
    auto& V = m.solver->vertices();
    for (int c = 0; c < m.physics->components(); ++c) V.U[c][grid.node(i, j)] = U[std::size_t(c)];
  }
  std::vector<const Front*> cracks() const {
    std::vector<const Front*> out;
    for (const auto& f : fronts)
      if (f.crack) out.push_back(&f);
    return out;
  }
};

// Connected pieces of the vertices with phi < 0 (4-neighbours).
int pieces(const Grid& g, const std::vector<double>& phi) {
  std::vector<char> seen(g.node_count(), 0);
  int n = 0;
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      if (!(phi[g.node(i, j)] < 0.0) || seen[g.node(i, j)]) continue;
      ++n;
      std::queue<std::pair<int, int>> q;
      q.push({i, j});
      seen[g.node(i, j)] = 1;
      while (!q.empty()) {
        auto [a, b] = q.front();
        q.pop();
        for (auto [da, db] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int c = a + da, d = b + db;
          if (c < 0 || d < 0 || c > g.cells[0] || d > g.cells[1]) continue;
          const std::size_t p = g.node(c, d);
          if (phi[p] < 0.0 && !seen[p]) seen[p] = 1, q.push({c, d});
        }
      }
    }
  return n;
}

TEST(Cracks, ACrackAcrossTheBodyCutsItInTwo) {
  Plate s;
  EXPECT_EQ(pieces(s.grid, s.ls.body(0)), 1);
  // A crack 0.04 mm open along y = 1 mm that runs out of the plate at both sides.
  s.fronts.push_back(box_front(1 * kH, 9.8 * kH, 19 * kH, 10.2 * kH, "plate.crack000000", true));
  s.ls.project(s.fronts, s.mats);
  EXPECT_EQ(pieces(s.grid, s.ls.body(0)), 2);
  // One that stops inside it leaves one piece, with the vertices on its line outside.
  s.fronts.back() = box_front(5 * kH, 9.8 * kH, 15 * kH, 10.2 * kH, "plate.crack000000", true);
  s.ls.project(s.fronts, s.mats);
  EXPECT_EQ(pieces(s.grid, s.ls.body(0)), 1);
  EXPECT_GT(s.ls.body(0)[s.grid.node(10, 10)], 0.0);
  EXPECT_LT(s.ls.body(0)[s.grid.node(10, 11)], 0.0);
}

TEST(Cracks, ABandOfFailedVerticesGrowsOneCrackAlongItsMiddle) {
  Plate s;
  for (int j = 9; j <= 11; ++j)
    for (int i = 4; i <= 16; ++i) s.set(i, j, true);
  Cracks cracks(s.scene, s.grid, s.sides);
  cracks.grow(s.fronts, s.mats, s.ls, 1e-7);
  const auto c = s.cracks();
  ASSERT_EQ(c.size(), 1u) << "the loops of the middle row are one crack";
  const auto [ylo, yhi] = std::minmax_element(c[0]->y.begin(), c[0]->y.end());
  EXPECT_GT(*ylo, 9.5 * kH) << "no loop on the row below";
  EXPECT_LT(*yhi, 10.5 * kH) << "no loop on the row above";
  const auto [xlo, xhi] = std::minmax_element(c[0]->x.begin(), c[0]->x.end());
  EXPECT_LT(*xlo, 4.0 * kH);
  EXPECT_GT(*xhi, 16.0 * kH);
  EXPECT_EQ(cracks.totals().nucleated, 13.0);
  EXPECT_EQ(cracks.totals().joined, 12.0);
  // The failed vertices of the middle row are outside the body now, the others inside.
  EXPECT_GT(s.ls.body(0)[s.grid.node(10, 10)], 0.0);
  EXPECT_LT(s.ls.body(0)[s.grid.node(10, 9)], 0.0);
  // Nothing fails any more there: a second call places no loop.
  cracks.grow(s.fronts, s.mats, s.ls, 2e-7);
  EXPECT_EQ(cracks.totals().nucleated, 13.0);
}

TEST(Cracks, ABodyWithoutCracksKeepsItsFailedMaterial) {
  Plate s;
  for (int j = 9; j <= 11; ++j)
    for (int i = 4; i <= 16; ++i) s.set(i, j, true);
  Scene scene = s.scene;
  scene.bodies[0].cracks = false;  // [[body]] cracks = false
  Cracks cracks(scene, s.grid, s.sides);
  cracks.grow(s.fronts, s.mats, s.ls, 1e-7);
  EXPECT_TRUE(s.cracks().empty());
  EXPECT_EQ(cracks.totals().nucleated, 0.0);
  EXPECT_LT(s.ls.body(0)[s.grid.node(10, 10)], 0.0) << "the failed vertex is still inside the body";
}

TEST(Cracks, ACrackGrowsAheadOfItsEndNotBesideItsFaces) {
  Plate s;
  for (int i = 4; i <= 10; ++i) s.set(i, 10, true);
  Cracks cracks(s.scene, s.grid, s.sides);
  cracks.grow(s.fronts, s.mats, s.ls, 1e-7);
  ASSERT_EQ(s.cracks().size(), 1u);
  // Then a vertex ahead of its end and one two cells beside its faces fail.
  s.set(11, 10, true);
  s.set(6, 12, true);
  cracks.grow(s.fronts, s.mats, s.ls, 2e-7);
  const auto c = s.cracks();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(cracks.totals().nucleated, 8.0) << "one loop ahead of the end, none beside the faces";
  EXPECT_GT(*std::max_element(c[0]->x.begin(), c[0]->x.end()), 11.0 * kH);
  EXPECT_LT(s.ls.body(0)[s.grid.node(6, 12)], 0.0);
}

TEST(Cracks, WhatTheLoopsTakeOutIsHandedOverExactly) {
  Plate s;
  for (int i = 4; i <= 16; ++i) s.set(i, 10, true);
  const double eps = kHeavisideWidthCells * kH;
  Cracks cracks(s.scene, s.grid, s.sides);
  std::vector<double> U0 = s.mats[0].solver->vertices().U[0];
  cracks.grow(s.fronts, s.mats, s.ls, 1e-7);
  // The content added to the vertices (the budget's measure with the new level set) is
  // the crack's area filled with the failed state's density.
  const MaterialBudget after = budget_of(s.grid, s.mats[0], s.mats[0].phi, eps);
  std::vector<double> U1 = s.mats[0].solver->vertices().U[0];
  s.mats[0].solver->vertices().U[0] = U0;
  const MaterialBudget before = budget_of(s.grid, s.mats[0], s.mats[0].phi, eps);
  const double added = after.mass - before.mass, handed = cracks.totals().mass_handed;
  EXPECT_NEAR(added, handed, 1e-12 * before.mass);
  double area = 0.0;
  for (const Front* f : s.cracks()) area += polygon_area(*f);
  EXPECT_GT(area, 0.0);
  EXPECT_NEAR(handed, U0[s.grid.node(10, 10)] * area, 1e-9 * handed);
  EXPECT_EQ(cracks.totals().mass_unplaced, 0.0);
  // The loops start thin: a loop of 0.15 h (0.07 h^2) and its bridge to the next (0.7 h
  // long, a marker spacing wide) take at most 0.2 h^2 each.
  EXPECT_LT(handed, 13 * 0.2 * kH * kH * U0[s.grid.node(10, 10)]);
}

// A closed polygon front through the points (in cells), markers a quarter cell apart.
Front polygon_front(const std::vector<std::pair<double, double>>& pts, const std::string& name) {
  Front f;
  f.name = name, f.body = "plate", f.crack = true;
  const double d = 0.25 * kH;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const auto [ax, ay] = pts[k];
    const auto [bx, by] = pts[(k + 1) % pts.size()];
    const int n = std::max(1, int(std::ceil(std::hypot(bx - ax, by - ay) * kH / d)));
    for (int q = 0; q < n; ++q) f.x.push_back((ax + (bx - ax) * q / n) * kH), f.y.push_back((ay + (by - ay) * q / n) * kH);
  }
  f.attributes.push_back({"nucleation_time", std::vector<double>(f.size(), 0.0)});
  return f;
}

TEST(Cracks, ASliverCutLooseIsHandedOverWideEnough) {
  // A crack around an island of material (1 x 1.1 cells) tied to the plate by a neck 0.2
  // cells wide; the vertex in the neck fails and its loop cuts the neck: the island is a
  // sliver (under merge_distance^2 = 1.56 h^2), the join fills it as void. Its content
  // exceeds 5 % of what the vertices within two cells hold (the void is around them), so
  // the hand-over reaches farther: no vertex gains more than 5 % of its density (measured:
  // 1.23 h^2 handed over, the largest gain 2.9 %; within two cells alone it was 16.5 %).
  Plate s;
  s.fronts.push_back(polygon_front({{6, 8}, {14, 8}, {14, 12}, {10.1, 12}, {10.1, 10.6}, {10.5, 10.6}, {10.5, 9.5},
                                    {9.5, 9.5}, {9.5, 10.6}, {9.9, 10.6}, {9.9, 12}, {6, 12}},
                                   "plate.crack000099"));
  s.ls.project(s.fronts, s.mats);
  ASSERT_LT(s.ls.body(0)[s.grid.node(10, 11)], 0.0) << "the neck's vertex is material";
  ASSERT_LT(s.ls.body(0)[s.grid.node(10, 10)], 0.0) << "so is the island's";
  s.set(10, 11, true);
  const double eps = kHeavisideWidthCells * kH;
  Cracks cracks(s.scene, s.grid, s.sides);
  const std::vector<double> U0 = s.mats[0].solver->vertices().U[0];
  const double area0 = polygon_area(s.fronts.back());
  cracks.grow(s.fronts, s.mats, s.ls, 1e-7);
  ASSERT_EQ(cracks.totals().nucleated, 1.0);
  ASSERT_EQ(s.cracks().size(), 1u) << "the loop joined the crack";
  EXPECT_GT(s.ls.body(0)[s.grid.node(10, 10)], 0.0) << "the island is void now";
  const double grown = polygon_area(*s.cracks()[0]) - area0;
  EXPECT_GT(grown, 1.0 * kH * kH);
  EXPECT_LT(grown, 1.56 * kH * kH);
  const std::vector<double> U1 = s.mats[0].solver->vertices().U[0];
  double gain = 0.0;
  for (std::size_t p = 0; p < U0.size(); ++p)
    if (U0[p] > 0.0) gain = std::max(gain, U1[p] / U0[p] - 1.0);
  std::printf("sliver: grown %.3f h^2, largest density gain %.4f\n", grown / (kH * kH), gain);
  EXPECT_GT(gain, 0.0);
  EXPECT_LE(gain, 0.05 * (1 + 1e-12));
  // Every bit of it placed: the budget's change is what was handed over.
  const MaterialBudget after = budget_of(s.grid, s.mats[0], s.mats[0].phi, eps);
  s.mats[0].solver->vertices().U[0] = U0;
  const MaterialBudget before = budget_of(s.grid, s.mats[0], s.mats[0].phi, eps);
  EXPECT_NEAR(after.mass - before.mass, cracks.totals().mass_handed, 1e-12 * before.mass);
  EXPECT_EQ(cracks.totals().mass_unplaced, 0.0);
}

}  // namespace
}  // namespace crater::multimaterial

namespace crater::multimaterial {
namespace {

// Faces that close again stay two faces: a crack squeezed to an opening of 2e-9 m keeps its
// markers through the tracker's reseeding (which merges only neighbours along a front, never
// the markers of the two faces) and through merge_all (a loop never merges with itself), and
// the vertices on its line stay outside the body: the two sides never become one region.
TEST(Cracks, ClosedFacesStayTwoFaces) {
  Plate s;
  Front closed = box_front(5 * kH, 10 * kH - 1e-9, 15 * kH, 10 * kH + 1e-9, "plate.crack000000", true);
  const std::size_t n = closed.size();
  ReseedBounds b;
  b.merge_below = 0.25 * 0.25 * kH, b.insert_above = 6 * 0.25 * kH;
  reseed_front(closed, b);
  EXPECT_GE(closed.size(), n - 4) << "only the markers across the two short ends may merge";
  int upper = 0, lower = 0;
  for (std::size_t k = 0; k < closed.size(); ++k) (closed.y[k] > 10 * kH ? upper : lower) += 1;
  EXPECT_GT(upper, 30);
  EXPECT_GT(lower, 30);
  std::vector<Front> one{closed};
  EXPECT_EQ(merge_all(one, 1.25 * kH), 0);
  s.fronts.push_back(closed);
  s.ls.project(s.fronts, s.mats);
  for (int i = 6; i <= 14; ++i) {
    EXPECT_GE(s.ls.body(0)[s.grid.node(i, 10)], 0.0) << "vertex " << i << " on the closed crack's line";
    EXPECT_LT(s.ls.body(0)[s.grid.node(i, 9)], 0.0);
    EXPECT_LT(s.ls.body(0)[s.grid.node(i, 11)], 0.0);
  }
}

// The ghost state on a crack's line between two faces that move toward or away from each
// other at 10 m/s, each side at rest in stress: the pressure the ghost carries.
double crack_ghost_pressure(double half_opening, double v_closing, long& contacts) {
  Plate s;
  s.fronts.push_back(box_front(5 * kH, 10 * kH - half_opening, 15 * kH, 10 * kH + half_opening,
                               "plate.crack000000", true));
  s.ls.project(s.fronts, s.mats);
  Material& m = s.mats[0];
  auto& V = m.solver->vertices();
  for (int j = 0; j <= s.grid.cells[1]; ++j)
    for (int i = 0; i <= s.grid.cells[0]; ++i) {
      std::vector<double> w = m.dormant, U(w.size());
      w[2] = j > 10 ? -v_closing : v_closing;  // above moving down and below up: closing
      m.physics->to_conserved(w.data(), U.data());
      for (int c = 0; c < m.physics->components(); ++c) V.U[c][s.grid.node(i, j)] = U[std::size_t(c)];
    }
  auto coupling = make_coupling(s.scene, s.grid);
  contacts = coupling->fill(s.mats).contact;
  double U[kMaxComponents], w[kMaxComponents];
  const std::size_t p = s.grid.node(10, 10);
  EXPECT_GT(m.phi[p], 0.0) << "the vertex on the crack's line is a ghost";
  for (int c = 0; c < m.physics->components(); ++c) U[c] = V.U[c][p];
  m.physics->to_primitive(U, w);
  EXPECT_NEAR(w[2], 0.0, 1e-9) << "the mean of the two sides' normal velocity";
  return w[3];
}

// Crack faces that close again touch: within contact_gap (half a cell) the thin-void ghost
// carries the contact's compression (rho c_L dv, here 10 m/s into Al 1100 at rest: 0.18
// GPa), so the faces stop each other instead of passing through; pulled apart they
// separate with no traction, and an open crack (a cell wide) carries none either way.
TEST(Cracks, ClosingFacesTouchAndSeparateUnderTension) {
  long contacts = 0;
  const double closed = 0.05 * kH, open = 0.5 * kH;
  const double p_closing = crack_ghost_pressure(closed, 10.0, contacts);
  std::printf("closing crack: ghost pressure %.4g Pa, %ld contact ghosts\n", p_closing, contacts);
  EXPECT_GT(contacts, 0);
  // The acoustic contact of two equal sides: rho0 c_L v, Al 1100 (data/materials.toml:
  // rho0 2770, c0 5386, G 27.1 GPa): c_L^2 = c0^2 + 4 G / (3 rho0), 1.796e8 Pa (the
  // porosity xi0 = 1e-4 moves it by 1e-4).
  const double rho0 = 2770.0, cL = std::sqrt(5386.0 * 5386.0 + 4.0 * 27.1e9 / (3.0 * rho0));
  EXPECT_NEAR(p_closing, rho0 * cL * 10.0, 1e-3 * rho0 * cL * 10.0);
  const double p_opening = crack_ghost_pressure(closed, -10.0, contacts);
  EXPECT_EQ(contacts, 0);
  EXPECT_NEAR(p_opening, 0.0, 1.0) << "separated: no traction";
  const double p_open = crack_ghost_pressure(open, 10.0, contacts);
  EXPECT_EQ(contacts, 0);
  EXPECT_NEAR(p_open, 0.0, 1.0) << "a crack a cell wide: no contact yet";
}

}  // namespace
}  // namespace crater::multimaterial
