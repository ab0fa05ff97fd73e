// The halo exchange is the solver's only way to fill ghost centres: two blocks, each a
// solver of its own in a thread of its own, whose halo copies the other block's interior
// across their common sides, march bit for bit like the one solver of the whole grid. And
// the serial exchange's vertex ghosts of a node velocity field are its mirror images.
#include <gtest/gtest.h>

#include <condition_variable>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/errors.hpp"
#include "helpers.hpp"
#include "solve/cese/halo.hpp"

namespace crater {
namespace {

using cese::Boundary;

// Two threads meet here.
class Barrier {
 public:
  void wait() {
    std::unique_lock<std::mutex> lock(m_);
    const long generation = generation_;
    if (++waiting_ == 2) {
      waiting_ = 0;
      ++generation_;
      cv_.notify_all();
    } else {
      cv_.wait(lock, [&] { return generation_ != generation; });
    }
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  int waiting_ = 0;
  long generation_ = 0;
};

// What the two blocks share: the meeting point and where each one's centres are.
struct Meeting {
  Barrier barrier;
  cese::Level* centres[2] = {nullptr, nullptr};
  std::vector<char>* reduced[2] = {nullptr, nullptr};
};

// Block `me` of two equal blocks side by side along an x-periodic domain: both x sides
// face the other block; the y sides are the domain's, filled by their physical rule.
class NeighbourHalo : public cese::HaloExchange {
 public:
  NeighbourHalo(int me, Meeting& meeting, const Grid& block, std::shared_ptr<const Physics> physics,
                const cese::Boundaries& sides)
      : me_(me), meeting_(meeting), g_(block), fill_(block, std::move(physics), sides) {}

  void exchange(cese::Level& L) override {
    meeting_.centres[me_] = &L;
    meeting_.barrier.wait();  // both blocks have marched their centres
    const cese::Level& other = *meeting_.centres[1 - me_];
    across(
        [&](std::size_t to, std::size_t from) {
          for (std::size_t c = 0; c < L.U.size(); ++c) {
            L.U[c][to] = other.U[c][from];
            L.Ux[c][to] = other.Ux[c][from];
            L.Uy[c][to] = other.Uy[c][from];
          }
        },
        [&](int side, int k, int i) { fill_.fill(L, side, k, i); });
    meeting_.barrier.wait();  // neither block marches on before the other has copied
  }

  void exchange(std::vector<char>& red) override {
    meeting_.reduced[me_] = &red;
    meeting_.barrier.wait();
    const std::vector<char>& other = *meeting_.reduced[1 - me_];
    across([&](std::size_t to, std::size_t from) { red[to] = other[from]; },
           [&](int side, int k, int i) { fill_.fill_reduced(red, side, k, i); });
    meeting_.barrier.wait();
  }

  // The march does not call it (only the multimaterial front motion does).
  void exchange_velocity(std::vector<double>&, std::vector<double>&) override {
    throw std::logic_error("NeighbourHalo: no node velocity exchange between the test blocks");
  }

 private:
  // x ghosts from the other block's interior columns (its last ones below, its first ones
  // above), then the y sides over the padded width.
  template <class Copy, class Fill>
  void across(Copy copy, Fill fill) const {
    const int n0 = g_.cells[0], n1 = g_.cells[1], g = g_.ghost;
    for (int j = 0; j < n1; ++j)
      for (int k = 1; k <= g; ++k) {
        copy(g_.cell(-k, j), g_.cell(n0 - k, j));
        copy(g_.cell(n0 - 1 + k, j), g_.cell(k - 1, j));
      }
    for (int i = -g; i < n0 + g; ++i)
      for (int k = 1; k <= g; ++k) fill(2, k, i), fill(3, k, i);
  }

  int me_;
  Meeting& meeting_;
  Grid g_;
  cese::BoundaryFill fill_;
};

cese::Boundaries x_periodic_y_walls() {
  auto b = test::all_sides(Boundary::slip_wall);
  b[0].kind = b[1].kind = Boundary::periodic;
  return b;
}

// A smooth density and pressure wave moving along x between two walls (no shock, so the
// positivity fallback stays out of it).
void wave(double x, double y, double* w) {
  const double pi = 3.14159265358979323846;
  w[0] = 1.0 + 0.2 * std::sin(2 * pi * x) * (1.0 + 0.5 * std::cos(4 * pi * y));
  w[1] = 0.5, w[2] = 0.0;
  w[3] = 1.0 + 0.05 * std::cos(2 * pi * x);
}

// The whole grid [0, 1] x [0, 0.5] in 64 x 32 cells, or its lower or upper half along x
// (cell sizes and coordinates exact in binary, so that both describe the same points).
Grid grid_part(int part) {
  Grid g;
  g.cells = {part < 0 ? 64 : 32, 32};
  g.lower = {part == 1 ? 0.5 : 0.0, 0.0};
  g.upper = {part == 0 ? 0.5 : 1.0, 0.5};
  if (part == 0) g.block.after = {32, 0};
  if (part == 1) g.block.offset = {32, 0};
  return g;
}

TEST(Halo, TwoBlocksMarchLikeTheWholeGrid) {
  const int steps = 40;
  const auto physics = make_ideal_gas(1.4);
  const auto sides = x_periodic_y_walls();
  cese::Solver whole(grid_part(-1), physics, cese::Options{}, sides);
  whole.set_initial(wave);
  const double dt = whole.stable_dt(0.8);
  for (int s = 0; s < steps; ++s) whole.advance(dt);

  Meeting meeting;
  std::vector<std::unique_ptr<cese::Solver>> blocks;
  for (int b = 0; b < 2; ++b) {
    const Grid g = grid_part(b);
    EXPECT_EQ(g.global_cells(), (std::array<int, 2>{64, 32}));
    EXPECT_EQ(g.on_domain_side(0), b == 0);
    EXPECT_EQ(g.on_domain_side(1), b == 1);
    blocks.push_back(std::make_unique<cese::Solver>(
        g, physics, cese::Options{}, sides,
        std::make_unique<NeighbourHalo>(b, meeting, g, physics, sides)));
    blocks.back()->set_initial(wave);
  }
  std::vector<std::thread> threads;
  for (auto& block : blocks)
    threads.emplace_back([&block, dt] {
      for (int s = 0; s < steps; ++s) block->advance(dt);
    });
  for (auto& t : threads) t.join();

  ASSERT_EQ(whole.fallbacks(), 0);
  const Grid& G = whole.grid();
  const cese::Level& W = whole.vertices();
  long compared = 0, differing = 0, moved = 0;
  for (int b = 0; b < 2; ++b) {
    ASSERT_EQ(blocks[b]->fallbacks(), 0);
    const Grid& g = blocks[b]->grid();
    const cese::Level& B = blocks[b]->vertices();
    for (std::size_t c = 0; c < W.U.size(); ++c)
      for (int j = 0; j <= g.cells[1]; ++j)
        for (int i = 0; i <= g.cells[0]; ++i) {
          const std::size_t p = g.node(i, j), q = G.node(i + g.block.offset[0], j);
          for (auto part : {&cese::Level::U, &cese::Level::Ux, &cese::Level::Uy}) {
            const double a = (B.*part)[c][p], e = (W.*part)[c][q];
            ++compared;
            if (std::memcmp(&a, &e, sizeof a) != 0) ++differing;
          }
        }
  }
  // The wave has moved: the comparison is of a marched state, not of the initial one.
  cese::Solver start(grid_part(-1), physics, cese::Options{}, sides);
  start.set_initial(wave);
  for (std::size_t p = 0; p < G.node_count(); ++p)
    if (start.vertices().U[0][p] != W.U[0][p]) ++moved;
  EXPECT_EQ(compared, 2L * 4 * 33 * 33 * 3);
  EXPECT_EQ(differing, 0) << "of " << compared << " vertex values";
  EXPECT_GT(moved, 1000);
}

TEST(Halo, SerialExchangeNeedsTheWholeGrid) {
  try {
    cese::Solver s(grid_part(1), make_ideal_gas(1.4), cese::Options{}, x_periodic_y_walls());
    FAIL() << "a block of a larger grid was accepted without a halo exchange";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("whole grid as one block"), std::string::npos) << e.what();
  }
}

// Vertex ghosts of a node velocity field: each ghost vertex holds the value at its image,
// the normal component reversed once per mirror crossed (corners cross two), and the
// tangential one as well where the side is a clamped wall.
void check_velocity_ghosts(const cese::Boundaries& sides, Geometry geometry) {
  Grid g = test::square(6, 1.0, geometry);
  g.cells = {6, 5};
  cese::Solver s(g, make_ideal_gas(1.4), cese::Options{}, sides);
  std::vector<double> u(g.node_count(), 0.0), v(g.node_count(), 0.0);
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i)
      u[g.node(i, j)] = 1 + i + 10 * j, v[g.node(i, j)] = -(100 + i + 10 * j);
  s.halo().exchange_velocity(u, v);
  // Image index along an axis of ghost index a, and whether a mirror was crossed.
  auto image = [&](int axis, int a, bool& flip, bool& clamped) {
    const int n = g.cells[axis];
    if (a >= 0 && a <= n) return a;
    const cese::Boundary kind = sides[std::size_t(2 * axis + (a > n))].kind;
    if (kind == Boundary::periodic) return a < 0 ? n + a : a - n;
    if (kind == Boundary::outflow || kind == Boundary::inflow) return a < 0 ? 0 : n;
    flip = true;
    clamped = kind == Boundary::clamped_wall;
    return a < 0 ? -a : 2 * n - a;
  };
  int checked = 0;
  for (int j = -g.ghost; j <= g.cells[1] + g.ghost; ++j)
    for (int i = -g.ghost; i <= g.cells[0] + g.ghost; ++i) {
      bool fx = false, fy = false, cx = false, cy = false;
      const int si = image(0, i, fx, cx), sj = image(1, j, fy, cy);
      const bool flip_u = fx != cy, flip_v = fy != cx;  // each flip reverses the sign once
      const std::size_t p = g.node(i, j), q = g.node(si, sj);
      EXPECT_EQ(u[p], flip_u ? -u[q] : u[q]) << "u at vertex (" << i << ", " << j << ")";
      EXPECT_EQ(v[p], flip_v ? -v[q] : v[q]) << "v at vertex (" << i << ", " << j << ")";
      ++checked;
    }
  EXPECT_EQ(checked, (6 + 1 + 4) * (5 + 1 + 4));
}

TEST(Halo, VelocityGhostsMirrorAtAxisAndWalls) {
  auto b = test::all_sides(Boundary::outflow);
  b[0].kind = Boundary::axis;
  b[2].kind = Boundary::slip_wall;
  check_velocity_ghosts(b, Geometry::axisymmetric);
}

TEST(Halo, VelocityGhostsRotateAtClampedWalls) {
  auto b = test::all_sides(Boundary::outflow);
  b[0].kind = Boundary::axis;
  b[1].kind = Boundary::clamped_wall;
  b[2].kind = Boundary::clamped_wall;
  check_velocity_ghosts(b, Geometry::axisymmetric);
}

TEST(Halo, VelocityGhostsWrapPeriodicSides) {
  auto b = test::all_sides(Boundary::periodic);
  b[2].kind = Boundary::slip_wall;
  b[3].kind = Boundary::mirror;
  check_velocity_ghosts(b, Geometry::planar);
}

}  // namespace
}  // namespace crater
