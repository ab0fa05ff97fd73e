// The interface power of the ghost-fluid coupling (InterfaceCoupling::interface_power, what
// the conservation correction hands from one material to the other): two Al 1100 plates in
// planar contact along a vertical line x = x0, both compressed alike and moving together
// toward the right plate, so that the interface state is exactly their own (u* = u,
// sigma* = -p). The power on the left plate is then -p u times the line's length whatever
// x0's place between two vertex columns. Integrated on one side of the smoothed delta (twice
// its weight) the discrete sum ranges from 0.33 to 1.65 of that as x0 crosses a cell; on
// both sides it is the whole delta's, which sums to one for any offset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solve/multimaterial/coupling.hpp"
#include "tests/unit/plate_scene.hpp"

namespace crater::multimaterial {
namespace {

constexpr double kH = test::kPlateCell;

// The power on the left plate over -p u L, the interface at x0 = (10 + s) cells.
double power_ratio(double s) {
  const double x0 = (10.0 + s) * kH;
  char x0_mm[32];
  std::snprintf(x0_mm, sizeof x0_mm, "\"%.9g mm\"", x0 * 1e3);
  // The left plate from x = 0.5 mm to x0, the right one (another material: an interface)
  // from x0 to 1.5 mm, across the grid (their fronts a cell past its open sides y = 0, 2 mm).
  const std::string text = test::plate_scene(
      "power", "[\"0.5 mm\", \"0 mm\"]", std::string("[") + x0_mm + ", \"2 mm\"]",
      std::string("[materials.al2]\nuse = \"al1100\"\n[[body]]\nname = \"right\"\nshape = \"box\"\n") +
          "material = \"al2\"\nlower = [" + x0_mm + ", \"0 mm\"]\nupper = [\"1.5 mm\", \"2 mm\"]\n");
  Front left = test::box_front(5 * kH, -kH, x0, 21 * kH, "plate", false);
  Front right = test::box_front(x0, -kH, 15 * kH, 21 * kH, "right", false);
  right.body = "right";
  test::PlateState st(text, "power.toml", left);
  st.fronts.push_back(right);
  st.ls.project(st.fronts, st.mats);
  EXPECT_EQ(st.mats.size(), 2u);
  const double u = 10.0;
  double p = 0.0;
  for (Material& m : st.mats) {
    std::vector<double> w = m.dormant, U(w.size());
    w[1] = u, w[3] = p = 1e8;  // 0.1 GPa
    m.physics->to_conserved(w.data(), U.data());
    auto& V = m.solver->vertices();
    for (std::size_t q = 0; q < st.grid.node_count(); ++q)
      for (int c = 0; c < m.physics->components(); ++c) V.U[c][q] = U[std::size_t(c)];
  }
  auto coupling = make_coupling(st.scene, st.grid);
  coupling->fill(st.mats);
  const double length = 2e-3;
  EXPECT_NEAR(coupling->interface_power(0), -coupling->interface_power(1), 1e-12 * p * u * length)
      << "what the left plate gives the right one receives";
  return coupling->interface_power(0) / (-p * u * length);
}

TEST(InterfacePower, PlanarContactAtAnyOffsetFromTheVertices) {
  for (double s : {0.05, 0.3, 0.5, 0.7, 0.95}) EXPECT_NEAR(power_ratio(s), 1.0, 1e-6) << "offset " << s << " cell";
}

}  // namespace
}  // namespace crater::multimaterial
