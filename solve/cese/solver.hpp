#pragma once
// The CE/SE solver on a uniform rectangular grid (CESE.md section 3): two families of
// solution points, vertices V (grid nodes) and centres C (cell centres), each holding U,
// U_x, U_y per component. A full step of size dt is two half steps: C <- V, then V <- C.
// Between steps the state lives at the vertices; that, with time and cycle, is the whole
// restartable state.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "solve/cese/halo.hpp"
#include "solve/cese/level.hpp"
#include "solve/cese/options.hpp"
#include "solve/physics/physics.hpp"

namespace crater::cese {

enum class Location { node, cell };

// A named array of the solver state, for checkpoints.
struct NamedArray {
  std::string name;            // e.g. "node/rho", "node/rho_x"
  std::vector<double>* data;   // padded grid layout of Grid::node()/Grid::cell()
  Location location;
};

// Sets the primitive state w (physics.primitive_names()) at point (x, y).
using InitialState = std::function<void(double x, double y, double* w)>;

class Solver {
 public:
  // halo: how the ghost centres are filled (halo.hpp); none: SerialHalo, for a grid that
  // is the whole domain. A decomposed run passes its own exchange for its block.
  Solver(const Grid& grid, std::shared_ptr<const Physics> physics, const Options& options,
         const Boundaries& boundaries, std::unique_ptr<HaloExchange> halo = nullptr);

  // U at every vertex from f; derivatives from differences of U at +-h/2 combined by the
  // scheme's weighting (so a discontinuity starts with zero slope, a smooth field with a
  // second-order one).
  void set_initial(const InitialState& f);

  // Largest dt with cfl * hmin / max(|velocity| + c) over the vertices.
  double stable_dt(double cfl) const;
  // Largest time-step signal speed (|velocity| + c) over the vertices that the last step
  // marched (set_active_rows, set_active_columns; all of them when none are set), and
  // whether any vertex lies outside those: a caller that knows what they hold adds their
  // speed (the multimaterial mode: its dormant state).
  double max_speed_marched(bool& outside) const;
  // The vertex (i, j) of the largest signal speed over the grid, or over the vertices p with
  // (*phi)[p] < below where phi is given; returns the speed (-1: no vertex). For the message
  // of a collapsed time step, not the step itself.
  double fastest_vertex(const std::vector<double>* phi, double below, int& i, int& j) const;
  // "vertex (i=.., j=..) x=.. m y=.. m (rho = .., velocity (u, v) m/s)": a vertex's place and
  // state for a run's messages.
  std::string vertex_text(int i, int j) const;
  // One full step of size dt (both half steps). Throws RunError at a non-physical state.
  void advance(double dt);
  // Steps until t_end (last step shortened to land on it); returns the number of steps.
  long run_until(double t_end, double cfl, long max_steps = -1);

  // The complete state for checkpoints: vertex arrays U, U_x, U_y of each component.
  std::vector<NamedArray> arrays();
  double time() const { return time_; }
  long cycle() const { return cycle_; }
  // The family holding the current state between steps: always 0 (vertices); kept as a
  // scalar so that a checkpoint says so explicitly.
  int level() const { return 0; }
  void set_time(double t) { time_ = t; }
  // Vertex rows to march (1) and to leave as they are (0); empty: all of them. A centre
  // row is marched where either of its vertex rows is. Rows left out keep their values:
  // the caller must keep them at a state that nothing marched reads for anything it
  // keeps (the multimaterial mode leaves out the rows of a material's dormant state,
  // which its ghost fill resets every step). Results in the marched rows are the same.
  void set_active_rows(std::vector<char> vertex_rows) { active_rows_ = std::move(vertex_rows); }
  // Vertex columns to march in each vertex row, [first, last] (first > last: none); empty:
  // all of them. Each half step marches the new points that the vertices of these windows
  // read: a centre between vertex columns i and i + 1 where either is in a window of the
  // vertex rows above or below it. Points outside the windows keep their values, under the
  // same contract as the rows of set_active_rows (which still apply: a row left out there
  // is left out whatever its window). Results inside the windows are the same.
  void set_active_columns(std::vector<std::array<int, 2>> vertex_columns) {
    active_columns_ = std::move(vertex_columns);
  }
  // Whether the last step may have written vertex (i, j): inside its rows and windows, or
  // anywhere while none were set.
  bool may_have_marched(int i, int j) const {
    if (!active_rows_.empty() && !(j < int(active_rows_.size()) && active_rows_[std::size_t(j)])) return false;
    if (active_columns_.empty() || j >= int(active_columns_.size())) return true;
    const auto& w = active_columns_[std::size_t(j)];
    return i >= w[0] && i <= w[1];
  }
  void set_cycle(long c) { cycle_ = c; }

  const Grid& grid() const { return grid_; }
  // The ghost exchange of this block (also for node fields outside the solver's state, such
  // as the node velocity that moves the fronts).
  HaloExchange& halo() const { return *halo_; }
  const Physics& physics() const { return *physics_; }
  const Options& options() const { return options_; }
  const Level& vertices() const { return V_; }
  const Level& centres() const { return C_; }
  Level& vertices() { return V_; }

  // Primitive state at vertex (i, j).
  void primitive_at_node(int i, int j, double* w) const;
  // Integral of component c over the domain at the current (vertex) level: the SE
  // expansions integrated over their parts inside the domain, weighted by r in r-z.
  // In a closed box mass and energy integrals are conserved to round-off.
  double integral(int c) const;
  // Old solution elements reduced to constants by the positivity fallback so far (a
  // diagnostic, not state; see march.cpp).
  long fallbacks() const { return fallbacks_; }
  // True when this run marches the r-weighted conservative r-z form (Options::
  // axisymmetric_form resolved for this grid and physics).
  bool r_weighted() const { return r_weighted_; }
  // r-weighted form: reduced SEs whose r-weighted mean state was not admissible, so that
  // the reduction kept U and lost the slope's share of the content (a diagnostic).
  long unconserved_reductions() const { return unconserved_reductions_; }

 private:
  void half_step(Level& src, Level& dst, bool to_cells, double dt);
  // Columns [a, b) of each new row to compute.
  using Windows = std::vector<std::array<int, 2>>;
  void march_rows(const Level& src, Level& dst, bool to_cells, double dt,
                  const std::vector<char>* only, const Windows* cols,
                  const std::vector<char>* reduced,
                  const std::vector<char>* lxf, std::vector<std::vector<int>>& bad,
                  bool reuse_rows = false);
  bool clipped_side(int side) const;
  void content_weights(bool node, int i, double& w0, double& w1, bool& clipped) const;
  void throw_bad_state(bool cells, int i, int j, const Level& L) const;

  Grid grid_;
  std::shared_ptr<const Physics> physics_;
  Options options_;
  Boundaries bc_;
  int nc_;
  Level V_, C_;
  double time_ = 0.0;
  long cycle_ = 0;
  long fallbacks_ = 0;
  long unconserved_reductions_ = 0;
  bool r_weighted_ = false;
  int half_ = 0;  // half step being taken (1 or 2), for messages
  std::unique_ptr<HaloExchange> halo_;  // the only filler of ghost centres
  std::vector<char> active_rows_;  // set_active_rows; empty: every row
  std::vector<std::array<int, 2>> active_columns_;  // set_active_columns; empty: every column
};

}  // namespace crater::cese
