#pragma once
// Geometry of marker fronts and their projection onto the grid as a level set.
// Sign convention: phi < 0 inside a body, > 0 outside. A closed front runs
// counter-clockwise; an ends_on_axis front is closed by its mirror image across x = 0;
// an open front that does not end on the axis (a crack) has no inside.
#include <vector>

#include "core/front.hpp"
#include "core/grid.hpp"

namespace crater {

// Half width of the smoothed Heaviside, in cells. The paper (eq. 32) uses a sharp
// indicator; 1.5 h is the usual width (Sussman et al. 1994) and ours by choice.
constexpr double kHeavisideWidthCells = 1.5;
// Default half width of the band in which signed_distance is exact, in cells.
constexpr double kDefaultBandCells = 4.0;

// Smoothed Heaviside of half width eps (eps <= 0: sharp, H(0) = 1 as in eq. 32).
double heaviside(double phi, double eps);

// Exact signed distance to the front (nearest segment) at every cell centre, ghosts
// included (phi resized to g.cell_count()). Exact within band_cells * h of the front;
// farther cells hold +-band_cells * h with the correct sign (crossing parity per row).
// Cost: O(markers * band^2 + cells), no marker-cell pairs beyond the band.
// An open front without an inside gets the unsigned distance (>= 0).
void signed_distance(const Front& f, const Grid& g, std::vector<double>& phi,
                     double band_cells = kDefaultBandCells);

// A block of cell indices, ghosts included: [i0, i1] x [j0, j1].
struct CellWindow {
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};

// signed_distance on the cells within band_cells * h (and a cell more) of the box of f's
// markers only, the window it returns: phi is sized g.cell_count() and holds the values
// of signed_distance there, nothing elsewhere (where those are +band_cells * h: outside
// the box, and beyond the band). For a small front in a large grid, e.g. a crack (its
// level set changes its body's only within that window), it costs the window, not the grid.
CellWindow signed_distance_near(const Front& f, const Grid& g, std::vector<double>& phi,
                                double band_cells = kDefaultBandCells);

// The paper's projection (section 3.2): phi_A = n_B . (A - B), B the marker nearest to
// A (searched within the band), n_B the unit outward normal at B (mean of the normals of
// its two links). Outside the band +-band as above.
void nearest_marker_levelset(const Front& f, const Grid& g, std::vector<double>& phi,
                             double band_cells = kDefaultBandCells);

// Enclosed area (shoelace). ends_on_axis: area between the front and the axis in the
// half plane x >= 0. Open fronts without an inside: 0.
double polygon_area(const Front& f);
// Sum of link lengths (the axis closure of an ends_on_axis front not counted).
double front_length(const Front& f);
// Pairs of links of f that are not neighbours along it and cross properly (each link's
// ends strictly on both sides of the other): 0 for a simple polygon, more for a front
// folded over itself (a crack whose faces passed through each other, a tangle of loops).
long self_crossings(const Front& f);
// Sum over interior cells of H(-phi) h^2 with the smoothed Heaviside of half width
// width_cells * h (0: sharp indicator).
double levelset_area(const std::vector<double>& phi, const Grid& g,
                     double width_cells = kHeavisideWidthCells);
// The closed loop (x, y) clipped to the grid's box (Sutherland-Hodgman, side by side; the
// points where it crosses a side lie exactly on it): a crack's part inside the grid.
void clip_to_grid_box(const Grid& g, std::vector<double>& x, std::vector<double>& y);
// Crossing parity (mirror closure for ends_on_axis); false for open fronts.
bool point_inside(const Front& f, double x, double y);

// The closed polygon that bounds the inside: the front itself, or the front followed by
// its mirror image in reverse order (ends_on_axis). Empty for open cracks.
void closed_outline(const Front& f, std::vector<double>& x, std::vector<double>& y);

}  // namespace crater
