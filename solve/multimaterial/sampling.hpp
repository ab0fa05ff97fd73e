#pragma once
// Reading a material's fields between the vertices: its level set, its state inside its
// region (the probes of the couplings and of the front velocity), and the moments of the
// solution elements that weight the budgets.
#include "core/grid.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

// The level set of m at (x, y), bilinear.
double phi_at(const Grid& g, const Material& m, double x, double y);

// Primitive state of m at (x, y): bilinear over the corners of the enclosing cell that are
// in m's region (weights renormalised), else the nearest real vertex within two cells.
// False where m has no vertex there.
bool probe(const Grid& g, const Material& m, double x, double y, double* w);

// Moment of the solution element of vertex i along an axis, clipped to the domain and
// r-weighted in r-z (as cese::Solver::integral).
double se_moment(const Grid& g, int axis, int i);

}  // namespace crater::multimaterial
