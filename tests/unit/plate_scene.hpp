#pragma once
// Hand-made multimaterial states for unit tests: a 2 x 2 mm planar grid of 0.1 mm cells with
// one Al 1100 plate (a box) at rest, and the marker loop of a box.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/front.hpp"
#include "core/scene.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/material.hpp"
#include "solve/scheme_setup.hpp"

namespace crater::test {

constexpr double kPlateCell = 1e-4;  // m

// The scene's text: the plate from lower to upper (in mm, as TOML values), every side open,
// then `extra` (more tables, e.g. [cracks] or [materials.al.damage]).
inline std::string plate_scene(const std::string& name, const std::string& lower, const std::string& upper,
                               const std::string& extra = "") {
  return "[scene]\nname = \"" + name +
         "\"\ngeometry = \"planar\"\nend_time = \"1 us\"\n"
         "[grid]\nlower = [0.0, 0.0]\nupper = [\"2 mm\", \"2 mm\"]\ncells = [20, 20]\n"
         "[solver]\nmode = \"multimaterial\"\n"
         "[materials.al]\nuse = \"al1100\"\n"
         "[[body]]\nname = \"plate\"\nshape = \"box\"\nmaterial = \"al\"\nlower = " +
         lower + "\nupper = " + upper + "\n" + extra;
}

// The box [x0, x1] x [y0, y1] as a counter-clockwise loop of body "plate", markers a quarter
// cell apart; crack: a crack loop (its inside a void of the body).
inline Front box_front(double x0, double y0, double x1, double y1, const std::string& name, bool crack) {
  Front f;
  f.name = name, f.body = "plate", f.crack = crack;
  const double d = 0.25 * kPlateCell;
  auto edge = [&](double ax, double ay, double bx, double by) {
    const int n = std::max(1, int(std::ceil(std::hypot(bx - ax, by - ay) / d)));
    for (int k = 0; k < n; ++k) f.x.push_back(ax + (bx - ax) * k / n), f.y.push_back(ay + (by - ay) * k / n);
  };
  edge(x0, y0, x1, y0), edge(x1, y0, x1, y1), edge(x1, y1, x0, y1), edge(x0, y1, x0, y0);
  return f;
}

// A scene's materials, level sets and fronts, built as the multimaterial mode builds them
// (the fronts' level sets are the caller's to project once the states are set).
struct PlateState {
  Scene scene;
  Grid grid = scene.grid;
  multimaterial::SideRules sides = multimaterial::SideRules::of(scheme_boundaries(scene));
  std::vector<multimaterial::Material> mats = multimaterial::build_materials(scene, grid);
  multimaterial::LevelSets ls{scene, grid, sides};
  std::vector<Front> fronts;
  PlateState(const std::string& text, const std::string& path, Front outline)
      : scene(parse_scene_text(text, path)), fronts{std::move(outline)} {}
};

}  // namespace crater::test
