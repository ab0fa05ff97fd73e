#pragma once
// Uniform rectangular grid, planar (x-y) or axisymmetric (r-z, first axis r).
// Cell (i, j) spans [lower + i h, lower + (i+1) h]; interior cells are 0..n-1, ghost
// cells -g..-1 and n..n+g-1. Nodes (cell vertices) are 0..n, ghost nodes likewise.
// Geometry lives here only: kernels ask the grid for radii and volumes, never branch on
// planar/axisymmetric themselves.
#include <array>
#include <cstddef>
#include <string>

namespace crater {

enum class Geometry { planar, axisymmetric };

inline const char* to_string(Geometry g) {
  return g == Geometry::planar ? "planar" : "axisymmetric";
}

struct Grid {
  Geometry geometry = Geometry::planar;
  std::array<int, 2> cells{0, 0};          // interior cell counts
  std::array<double, 2> lower{0.0, 0.0};   // physical extent (m)
  std::array<double, 2> upper{1.0, 1.0};
  int ghost = 2;

  double h(int axis) const { return (upper[axis] - lower[axis]) / cells[axis]; }
  double hmin() const { return h(0) < h(1) ? h(0) : h(1); }

  // Coordinates of cell centres and nodes, valid for ghost indices too.
  double xc(int i) const { return lower[0] + (i + 0.5) * h(0); }
  double yc(int j) const { return lower[1] + (j + 0.5) * h(1); }
  double xn(int i) const { return lower[0] + i * h(0); }
  double yn(int j) const { return lower[1] + j * h(1); }

  // Padded array sizes (with ghosts) for cell-centred and node-centred arrays.
  int cell_nx() const { return cells[0] + 2 * ghost; }
  int cell_ny() const { return cells[1] + 2 * ghost; }
  int node_nx() const { return cells[0] + 1 + 2 * ghost; }
  int node_ny() const { return cells[1] + 1 + 2 * ghost; }
  std::size_t cell_count() const { return std::size_t(cell_nx()) * cell_ny(); }
  std::size_t node_count() const { return std::size_t(node_nx()) * node_ny(); }

  // Flat index, row-major with the first axis fastest; i, j may be ghost indices.
  std::size_t cell(int i, int j) const {
    return std::size_t(j + ghost) * cell_nx() + std::size_t(i + ghost);
  }
  std::size_t node(int i, int j) const {
    return std::size_t(j + ghost) * node_nx() + std::size_t(i + ghost);
  }

  bool axisymmetric() const { return geometry == Geometry::axisymmetric; }
  // Radius used for volume weighting: r in r-z, 1 in planar.
  double radius_weight(double x) const { return axisymmetric() ? x : 1.0; }
  // Volume of interior cell (i, j) per radian (r-z) or per unit depth (planar).
  double cell_volume(int i, int j) const {
    (void)j;
    return h(0) * h(1) * radius_weight(xc(i));
  }
  bool contains(double x, double y) const {
    return x >= lower[0] && x <= upper[0] && y >= lower[1] && y <= upper[1];
  }

  // This grid as a block of a domain decomposition: the cells of the whole grid before
  // this block (its offset) and after it, along each axis. cells, lower and upper are the
  // block's own. Every run is one block today (both zero: the grid is the whole domain).
  struct Block {
    std::array<int, 2> offset{0, 0};
    std::array<int, 2> after{0, 0};
  };
  Block block;

  // Cell counts of the whole grid.
  std::array<int, 2> global_cells() const {
    return {block.offset[0] + cells[0] + block.after[0], block.offset[1] + cells[1] + block.after[1]};
  }
  bool whole() const {
    return block.offset[0] == 0 && block.offset[1] == 0 && block.after[0] == 0 && block.after[1] == 0;
  }
  // Whether side (0 x-lower, 1 x-upper, 2 y-lower, 3 y-upper) of this block lies on the
  // domain's boundary (else a neighbour block is behind it).
  bool on_domain_side(int side) const {
    return (side % 2 == 0 ? block.offset : block.after)[std::size_t(side / 2)] == 0;
  }
};

// "<nx>x<ny>": a level's tag in the names of its files.
inline std::string cells_tag(const Grid& g) { return std::to_string(g.cells[0]) + "x" + std::to_string(g.cells[1]); }

}  // namespace crater
