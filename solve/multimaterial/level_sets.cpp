#include "solve/multimaterial/level_sets.hpp"

#include <algorithm>
#include <cmath>

#include "core/levelset.hpp"

namespace crater::multimaterial {

namespace {

// Loops over the vertices that do only a few operations each run in threads only on
// grids this large: on smaller ones waking the threads costs more than the loop.
constexpr std::ptrdiff_t kThreadedVertices = std::ptrdiff_t(1) << 17;

// The grid whose cell centres are the vertices of g (signed_distance works on centres).
Grid vertex_grid(const Grid& g) {
  Grid s = g;
  s.cells = {g.cells[0] + 1, g.cells[1] + 1};
  for (int a = 0; a < 2; ++a) {
    s.lower[a] = g.lower[a] - 0.5 * g.h(a);
    s.upper[a] = g.upper[a] + 0.5 * g.h(a);
  }
  return s;
}

// A front as the level set of a mirror-walled grid sees it: markers lying on a wall
// side (a mirror) are pushed out of the grid by `offset` along the wall normal (into the
// ghost layer, where the inside test of signed_distance still sees them), so that
// the face a body presses against the wall is no interface (the wall is a mirror: the
// body continues into its image), and the faces meeting the wall continue straight
// through it. Without this the vertices on the wall, at distance 0 from the pressed face,
// would be filled as a free surface and the body would let go of the wall. On an open
// (outflow) side the same holds for another reason: a body that reaches it goes on beyond
// the grid, so the face its markers were clamped to is no surface either (the solver's
// outflow condition carries the material out; a free-surface fill there reflected it, and
// its boundary vertices counted half in the budgets, so half of what left went unaccounted).
Front wall_extended(const Front& f, const Grid& g, const SideRules& sides, double offset) {
  Front e = f;
  const double tol = 1e-6 * g.hmin();
  auto extend = [&](int side) { return sides.wall[std::size_t(side)] || sides.open[std::size_t(side)]; };
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (extend(0) && e.x[k] <= g.lower[0] + tol) e.x[k] = g.lower[0] - offset;
    if (extend(1) && e.x[k] >= g.upper[0] - tol) e.x[k] = g.upper[0] + offset;
    if (extend(2) && e.y[k] <= g.lower[1] + tol) e.y[k] = g.lower[1] - offset;
    if (extend(3) && e.y[k] >= g.upper[1] - tol) e.y[k] = g.upper[1] + offset;
    // Two bodies that touch share a face; where that face runs along a row of vertices
    // both level sets are exactly 0 there and the vertex belongs to neither. A shift far
    // below any length of the problem (the same for every front) gives each such vertex
    // one owner, so the contact is found on both sides.
    e.y[k] += 1e-9 * g.hmin();
  }
  return e;
}

}  // namespace

LevelSets::LevelSets(const Scene& scene, const Grid& grid, const SideRules& sides)
    : grid_(grid), sides_(sides), band_cells_(scene.interfaces.band_cells + 3.0) {
  for (const auto& b : scene.bodies) body_names_.push_back(b.name);
  body_phi_.assign(body_names_.size(), {});
}

// A body's level set from its fronts: the union (minimum) of the insides of its surfaces,
// less the union of its cracks (the maximum with each crack's distance turned inside out):
// a crack that reaches a surface opens the body there, one that cuts it leaves two
// regions, without any surgery on the surface's markers. A crack's markers may lie in the
// ghost layer beyond a mirror side (front.hpp): they are not moved onto it as a surface's
// are (wall_extended), so a crack that meets the axis continues into its image.
void LevelSets::project(const std::vector<Front>& fronts, std::vector<Material>& mats) {
  const Grid vg = vertex_grid(grid_);
  const std::ptrdiff_t nodes = std::ptrdiff_t(grid_.node_count());
  for (auto& phi : body_phi_) {
    phi.resize(std::size_t(nodes));
#pragma omp parallel for schedule(static) if (nodes >= kThreadedVertices)
    for (std::ptrdiff_t p = 0; p < nodes; ++p) phi[std::size_t(p)] = 1e30;
  }
  // One front's signed distance, held over the fronts: each writes and is read in its own
  // window only, so the grid-sized array is allocated and zeroed once, not once per front.
  std::vector<double> phi;
  for (int pass = 0; pass < 2; ++pass)  // the surfaces, then the cracks cut out of them
    for (const auto& f : fronts)
      for (std::size_t b = 0; b < body_names_.size(); ++b)
        if (f.body == body_names_[b] && f.crack == (pass == 1)) {
          std::vector<double>& bp = body_phi_[b];
          if (f.crack) {
            // Only near its box: beyond it the crack's -phi is -band, and the body's level set
            // is no lower than that anywhere (its surfaces' distances are clamped at the band),
            // so the maximum leaves it as it is (the level sets of the moved fronts were 29 % of
            // the plugging step at 0.125 mm, the plate's cracks walking the whole grid).
            const CellWindow w = signed_distance_near(f, vg, phi, band_cells_);
            // In threads only for a large window: a crack's few cells do not pay for waking them.
            const std::ptrdiff_t cells = std::ptrdiff_t(w.i1 - w.i0 + 1) * (w.j1 - w.j0 + 1);
#pragma omp parallel for schedule(static) if (cells >= kThreadedVertices)
            for (int j = w.j0; j <= w.j1; ++j)
              for (int i = w.i0; i <= w.i1; ++i) {
                const std::size_t p = vg.cell(i, j);
                bp[p] = std::max(bp[p], -phi[p]);
              }
          } else {
            // A surface near its box likewise; beyond it signed_distance holds the band's
            // distance, outside (the box holds the whole inside): the same value here.
            const CellWindow w =
                signed_distance_near(wall_extended(f, grid_, sides_, (grid_.ghost - 0.25) * grid_.hmin()), vg, phi, band_cells_);
            const double band = band_cells_ * vg.hmin(), beyond = std::sqrt(band * band);
            const int ni = vg.cell_nx();
#pragma omp parallel for schedule(static) if (nodes >= kThreadedVertices)
            for (int r = 0; r < vg.cell_ny(); ++r) {
              const int j = r - vg.ghost;
              const bool rows = j >= w.j0 && j <= w.j1;
              for (int q = 0; q < ni; ++q) {
                const int i = q - vg.ghost;
                const std::size_t p = vg.cell(i, j);
                bp[p] = std::min(bp[p], rows && i >= w.i0 && i <= w.i1 ? phi[p] : beyond);
              }
            }
          }
        }
  for (auto& m : mats) {
    // The union of the material's bodies, vertex by vertex (a parallel loop: each vertex
    // is its own minimum, whatever the threads).
    const std::size_t n = m.phi.size();
#pragma omp parallel for schedule(static) if (std::ptrdiff_t(n) >= kThreadedVertices)
    for (std::size_t p = 0; p < n; ++p) {
      double v = 1e30;
      for (int b : m.bodies) v = std::min(v, body_phi_[std::size_t(b)][p]);
      m.phi[p] = v;
    }
  }
}

void LevelSets::cells(const std::vector<Front>& fronts, std::vector<std::vector<double>>& out) const {
  for (std::size_t b = 0; b < body_names_.size(); ++b) {
    std::vector<double> phi(grid_.cell_count(), 1e30);
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& f : fronts)
        if (f.body == body_names_[b] && f.crack == (pass == 1)) {
          std::vector<double> one;
          signed_distance(f, grid_, one);
          for (std::size_t p = 0; p < phi.size(); ++p)
            phi[p] = f.crack ? std::max(phi[p], -one[p]) : std::min(phi[p], one[p]);
        }
    out[b] = phi;
  }
}

}  // namespace crater::multimaterial
