#include "preprocess/initial_state.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "preprocess/bodies.hpp"
#include "solve/modes.hpp"

namespace crater {

namespace {

// Bodies may touch (a flyer on a target) but not overlap: a cell centre deeper than half
// a cell inside two bodies at once is an overlap.
void check_overlaps(const RunState& s) {
  const Grid& g = s.grid();
  const double depth = 0.5 * g.hmin();
  for (std::size_t a = 0; a < s.levelsets.size(); ++a)
    for (std::size_t b = a + 1; b < s.levelsets.size(); ++b)
      for (int j = 0; j < g.cells[1]; ++j)
        for (int i = 0; i < g.cells[0]; ++i) {
          std::size_t c = g.cell(i, j);
          if (s.levelsets[a][c] < -depth && s.levelsets[b][c] < -depth) {
            char where[96];
            std::snprintf(where, sizeof where, "(%.6g, %.6g) m", g.xc(i), g.yc(j));
            throw InputError(s.scene.path + ": body[" + std::to_string(b) + "] ('" + s.scene.bodies[b].name +
                             "'): overlaps body[" + std::to_string(a) + "] ('" + s.scene.bodies[a].name +
                             "'): both contain the cell at " + where);
          }
        }
}

// Every body's outline lies inside the grid (gmsh bodies are known only once built) and
// spans at least a few marker spacings (smaller bodies cannot be represented).
void check_front_inside(const RunState& s, std::size_t b, const Front& f, double d) {
  const Grid& g = s.grid();
  const std::string who = s.scene.path + ": body[" + std::to_string(b) + "] ('" + s.scene.bodies[b].name + "'): ";
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (std::size_t k = 0; k < f.size(); ++k) {
    xlo = std::min(xlo, f.x[k]); xhi = std::max(xhi, f.x[k]);
    ylo = std::min(ylo, f.y[k]); yhi = std::max(yhi, f.y[k]);
  }
  const double tol = 1e-9 * std::max(g.upper[0] - g.lower[0], g.upper[1] - g.lower[1]);
  if (xlo < g.lower[0] - tol || xhi > g.upper[0] + tol || ylo < g.lower[1] - tol || yhi > g.upper[1] + tol) {
    char m[256];
    std::snprintf(m, sizeof m, "body extends outside the grid: spans [%g, %g] x [%g, %g] m, grid is [%g, %g] x [%g, %g] m",
                  xlo, xhi, ylo, yhi, g.lower[0], g.upper[0], g.lower[1], g.upper[1]);
    throw InputError(who + m);
  }
  if (std::max(xhi - xlo, yhi - ylo) < 2 * d)
    throw InputError(who + "smaller than two marker spacings (" + std::to_string(d) + " m); refine the grid");
}

}  // namespace

RunState build_initial_state(const Scene& scene) {
  RunState s;
  s.scene = scene;
  s.header.scene_text = scene.text;
  s.header.scene_path = scene.path;
  s.header.producer = std::string("crater-pre ") + CRATER_VERSION;
  s.header.next_output_time = scene.output.every_time;
  register_fields(s);
  const Grid& g = s.grid();
  const double d = scene.fronts.spacing * g.hmin();
  // 1. Fronts from gmsh, 2. their signed distance on the grid.
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    Front f;
    const BodySpec& body = scene.bodies[b];
    // gmsh cannot mesh a body far below the marker spacing: refuse it before trying.
    if ((body.shape == "disk" || body.shape == "sphere" || body.shape == "cylinder") && body.radius < d)
      throw InputError(scene.path + ": body[" + std::to_string(b) + "].radius: " + std::to_string(body.radius) +
                       " m is below the marker spacing " + std::to_string(d) + " m; refine the grid");
    try {
      f = build_body_front(body, g, d);
    } catch (const InputError& e) {
      throw InputError(scene.path + ": body[" + std::to_string(b) + "]: " + e.what());
    }
    check_front_inside(s, b, f, d);
    signed_distance(f, g, s.levelsets[b]);
    s.fronts.push_back(std::move(f));
  }
  // 3. Bodies must not overlap.
  check_overlaps(s);
  // 4. Initial fields of the scene's mode.
  set_initial_state(s);
  return s;
}

}  // namespace crater
