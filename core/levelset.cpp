#include "core/levelset.hpp"

#include <omp.h>

#include <cstdint>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Link-cell pairs of a front's distance below which one thread does it: about 0.2 ms of
// work (3 ns a pair, one thread), twice a parallel region's wake-up with passive threads.
// (The Taylor cylinder's outline at 80 x 208: 238 000 pairs, 0.77 ms.)
constexpr double kThreadedPairs = 1 << 16;

bool has_inside(const Front& f) { return f.closed || f.ends_on_axis; }

// Squared distance from (px, py) to the segment a-b.
inline double seg_dist2(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay;
  const double wx = px - ax, wy = py - ay;
  const double ee = ex * ex + ey * ey;
  double s = ee > 0 ? (wx * ex + wy * ey) / ee : 0.0;
  s = s < 0 ? 0 : (s > 1 ? 1 : s);
  const double dx = wx - s * ex, dy = wy - s * ey;
  return dx * dx + dy * dy;
}

// Index range of cell centres within [lo, hi] along an axis, clipped to the padded grid.
inline void centre_range(const Grid& g, int axis, double lo, double hi, int& a, int& b) {
  const double h = g.h(axis), o = g.lower[axis];
  a = static_cast<int>(std::ceil((lo - o) / h - 0.5));
  b = static_cast<int>(std::floor((hi - o) / h - 0.5));
  a = std::max(a, -g.ghost);
  b = std::min(b, g.cells[axis] + g.ghost - 1);
}

// Blocks of rows for the threaded loops: blocks of 4 rows, so that a front's dense rows (a
// body's flat face holds most of its links in a few rows) are shared out among the threads
// (each block walks only its own links, bin_links); one block on one thread.
int row_blocks(int rows) {
  if (omp_get_max_threads() == 1) return 1;
  return std::max(1, rows / 4);
}

// The index of cell (i, j) in an array over the window w, row-major.
inline std::size_t window_index(const CellWindow& w, int i, int j) {
  return std::size_t(j - w.j0) * std::size_t(w.i1 - w.i0 + 1) + std::size_t(i - w.i0);
}

// The window's rows in blocks (row_blocks of them, block b from row first[b] to first[b + 1]
// - 1) and each block's links: those whose rows, by row_range(k, ja, jb), meet the block's,
// in the order of k. The threaded loops over the blocks walk their own links only (a link
// meets the few blocks its rows reach, not all of them).
struct LinkBins {
  std::vector<int> first;
  std::vector<std::vector<std::uint32_t>> links;
  int blocks() const { return int(links.size()); }
};
template <class RowRange>
LinkBins bin_links(const CellWindow& w, std::size_t links, RowRange&& row_range) {
  const int rows = w.j1 - w.j0 + 1, blocks = row_blocks(rows);
  LinkBins b;
  b.first.resize(std::size_t(blocks) + 1);
  for (int k = 0; k <= blocks; ++k) b.first[std::size_t(k)] = w.j0 + int(std::int64_t(rows) * k / blocks);
  std::vector<int> block_of(std::size_t(rows > 0 ? rows : 0));
  for (int k = 0; k < blocks; ++k)
    for (int j = b.first[std::size_t(k)]; j < b.first[std::size_t(k) + 1]; ++j) block_of[std::size_t(j - w.j0)] = k;
  b.links.resize(std::size_t(blocks));
  for (std::size_t k = 0; k < links; ++k) {
    int ja, jb;
    row_range(k, ja, jb);
    ja = std::max(ja, w.j0), jb = std::min(jb, w.j1);
    if (ja > jb) continue;
    for (int q = block_of[std::size_t(ja - w.j0)]; q <= block_of[std::size_t(jb - w.j0)]; ++q)
      b.links[std::size_t(q)].push_back(std::uint32_t(k));
  }
  return b;
}

// The centre rows a link k of the closed outline (X, Y) may cross: one row more on each side,
// since a marker exactly at a row's height can round out of the range, and a lost crossing
// flips the sign of the whole row (add_crossings' half-open test decides each row exactly).
void crossing_rows(const std::vector<double>& Y, const Grid& g, std::size_t k, int& j0, int& j1) {
  const std::size_t l = (k + 1) % Y.size();
  centre_range(g, 1, std::min(Y[k], Y[l]), std::max(Y[k], Y[l]), j0, j1);
  j0 = std::max(j0 - 1, -g.ghost);
  j1 = std::min(j1 + 1, g.cells[1] + g.ghost - 1);
}

// The x of link k's crossings with the centre rows rlo..rhi, appended to cross[j - rlo]
// (half-open rule, so that a vertex on a row counts once).
void add_crossings(const std::vector<double>& X, const std::vector<double>& Y, const Grid& g, std::size_t k,
                   int rlo, int rhi, std::vector<std::vector<double>>& cross) {
  const std::size_t l = (k + 1) % X.size();
  const double ya = Y[k], yb = Y[l];
  int j0, j1;
  crossing_rows(Y, g, k, j0, j1);
  j0 = std::max(j0, rlo), j1 = std::min(j1, rhi);
  for (int j = j0; j <= j1; ++j) {
    const double y = g.yc(j);
    if ((ya <= y) == (yb <= y)) continue;
    cross[std::size_t(j - rlo)].push_back(X[k] + (y - ya) * (X[l] - X[k]) / (yb - ya));
  }
}

// inside[window_index(w, i, j)] = 1 where the centre of cell (i, j) of the window w is inside
// the closed outline (crossing parity along each row, half-open rule so that a vertex on a
// row counts once). Over the window only: a crack's is a few cells of the grid.
void inside_flags(const std::vector<double>& X, const std::vector<double>& Y, const Grid& g, const CellWindow& w,
                  std::vector<char>& inside) {
  inside.assign(std::size_t(w.i1 - w.i0 + 1) * std::size_t(w.j1 - w.j0 + 1), 0);
  // Rows in blocks, one thread each: every block walks its links in order and keeps the
  // crossings of its own rows, so each row sees the same crossings in the same order as a
  // serial walk (the result does not depend on the thread count).
  const LinkBins bins =
      bin_links(w, X.size(), [&](std::size_t k, int& j0, int& j1) { crossing_rows(Y, g, k, j0, j1); });
#pragma omp parallel for schedule(dynamic, 1)
  for (int blk = 0; blk < bins.blocks(); ++blk) {
    const int rlo = bins.first[std::size_t(blk)], rhi = bins.first[std::size_t(blk) + 1];  // rows rlo .. rhi - 1
    std::vector<std::vector<double>> cross(std::size_t(rhi - rlo));
    for (const std::uint32_t k : bins.links[std::size_t(blk)]) add_crossings(X, Y, g, k, rlo, rhi - 1, cross);
    for (int j = rlo; j < rhi; ++j) {
      auto& c = cross[std::size_t(j - rlo)];
      if (c.empty()) continue;
      std::sort(c.begin(), c.end());
      std::size_t m = 0;
      for (int i = w.i0; i <= w.i1; ++i) {
        const double x = g.xc(i);
        while (m < c.size() && c[m] < x) ++m;
        inside[window_index(w, i, j)] = static_cast<char>(m & 1);
      }
    }
  }
}

// Of the loop (x, y): keeps the part of the loop where s * (coordinate[axis] - bound) >= 0.
void clip_side(std::vector<double>& x, std::vector<double>& y, int axis, double bound, double s) {
  std::vector<double> ox, oy;
  const std::size_t n = x.size();
  auto coord = [&](std::size_t k) { return axis == 0 ? x[k] : y[k]; };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double dk = s * (coord(k) - bound), dl = s * (coord(l) - bound);
    if (dk >= 0) ox.push_back(x[k]), oy.push_back(y[k]);
    if ((dk >= 0) != (dl >= 0)) {
      const double t = dk / (dk - dl);
      double cx = x[k] + t * (x[l] - x[k]), cy = y[k] + t * (y[l] - y[k]);
      (axis == 0 ? cx : cy) = bound;  // exactly on the side, so that the side's edges are found
      ox.push_back(cx), oy.push_back(cy);
    }
  }
  x.swap(ox), y.swap(oy);
}

}  // namespace

double heaviside(double phi, double eps) {
  if (eps <= 0) return phi >= 0 ? 1.0 : 0.0;
  if (phi < -eps) return 0.0;
  if (phi > eps) return 1.0;
  return 0.5 * (1.0 + phi / eps + std::sin(kPi * phi / eps) / kPi);
}

void closed_outline(const Front& f, std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  if (!has_inside(f)) return;
  x = f.x;
  y = f.y;
  if (f.ends_on_axis) {
    for (std::size_t k = f.size(); k-- > 0;) {
      x.push_back(-f.x[k]);
      y.push_back(f.y[k]);
    }
  }
}

namespace {

// The points the distance is taken to: a front with an inside as its closed outline
// (closed_outline), an open one as its markers. Returns whether it has an inside.
bool distance_points(const Front& f, std::vector<double>& X, std::vector<double>& Y) {
  if (has_inside(f)) {
    closed_outline(f, X, Y);
    return true;
  }
  X = f.x;
  Y = f.y;
  return false;
}

// signed_distance to the points X, Y (distance_points) within the window w (see
// signed_distance_near): the cells of w get the same values, bit for bit, whatever the window.
void signed_distance_in(const std::vector<double>& X, const std::vector<double>& Y, bool inside, const Grid& g,
                        std::vector<double>& phi, double band_cells, const CellWindow& w) {
  const double band = band_cells * g.hmin();
  phi.resize(g.cell_count());
  const std::size_t n = X.size();
  const std::size_t links = inside ? n : (n ? n - 1 : 0);
  // A link's rows: within the band of its box for the distance, crossing_rows' for the inside.
  auto band_rows = [&](std::size_t k, int& j0, int& j1) {
    const std::size_t l = (k + 1) % n;
    centre_range(g, 1, std::min(Y[k], Y[l]) - band, std::max(Y[k], Y[l]) + band, j0, j1);
  };
  const LinkBins bins = bin_links(w, links, [&](std::size_t k, int& j0, int& j1) {
    band_rows(k, j0, j1);
    if (inside) {
      int c0, c1;
      crossing_rows(Y, g, k, c0, c1);
      j0 = std::min(j0, c0), j1 = std::max(j1, c1);
    }
  });
  // Rows in blocks, each block its own from start to end: the squared distances over its
  // rows (a minimum over its links, whose order does not matter), the crossings of its rows
  // in the order of the links (sorted), then phi: the serial result bit for bit, whatever
  // the threads. One parallel region per front, and none for a small one (a crack's window):
  // with OMP_WAIT_POLICY=passive each region wakes the sleeping threads, and the three
  // regions per front this had took as long on 2 threads as the work on 1 (Taylor 80 x 208).
  const double cells_per_link = (2.0 * band_cells + 1.0) * (2.0 * band_cells + 1.0);
  const bool threaded = double(links) * cells_per_link >= kThreadedPairs;
  const int ni = w.i1 - w.i0 + 1;
#pragma omp parallel for schedule(dynamic, 1) if (threaded)
  for (int blk = 0; blk < bins.blocks(); ++blk) {
    const int rlo = bins.first[std::size_t(blk)], rhi = bins.first[std::size_t(blk) + 1] - 1;
    // The block's squared distances, row-major from row rlo.
    std::vector<double> d2(std::size_t(ni) * std::size_t(rhi - rlo + 1), band * band);
    auto d2_at = [&](int i, int j) -> double& { return d2[std::size_t(j - rlo) * std::size_t(ni) + std::size_t(i - w.i0)]; };
    for (const std::uint32_t kk : bins.links[std::size_t(blk)]) {
      const std::size_t k = kk, l = (k + 1) % n;
      int i0, i1, j0, j1;
      band_rows(k, j0, j1);
      j0 = std::max(j0, rlo), j1 = std::min(j1, rhi);
      if (j0 > j1) continue;
      centre_range(g, 0, std::min(X[k], X[l]) - band, std::max(X[k], X[l]) + band, i0, i1);
      i0 = std::max(i0, w.i0), i1 = std::min(i1, w.i1);
      if (i0 > i1) continue;
      // seg_dist2 written out over a row with the link's constants hoisted, so that the
      // loop vectorises (the same operations in the same order: the same bits). As a
      // scalar loop this was 11 % of the plugging sketch's step at 0.5 mm. (Cutting each
      // row to the cells within the band of the link, a disk's chord instead of the box's
      // width, made bench-fronts' projection 2 times slower: the chord's square root and
      // range per row cost more than the 20 % of cells it skips.)
      const double ax = X[k], ay = Y[k], ex = X[l] - ax, ey = Y[l] - ay;
      const double ee = ex * ex + ey * ey;
      const double x0 = g.lower[0], hx = g.h(0);
      for (int j = j0; j <= j1; ++j) {
        const double yc = g.yc(j), wy = yc - ay;
        if (!(ee > 0)) {
          for (int i = i0; i <= i1; ++i) d2_at(i, j) = std::min(d2_at(i, j), seg_dist2(g.xc(i), yc, ax, ay, ax, ay));
          continue;
        }
        double* row = &d2_at(i0, j);  // row[i - i0]
#pragma omp simd
        for (int i = i0; i <= i1; ++i) {
          const double wx = (x0 + (i + 0.5) * hx) - ax;
          double t = (wx * ex + wy * ey) / ee;
          t = std::min(std::max(t, 0.0), 1.0);  // the clamp of seg_dist2
          const double dx = wx - t * ex, dy = wy - t * ey;
          const double q = dx * dx + dy * dy;
          double& r = row[i - i0];
          r = q < r ? q : r;  // std::min(r, q)
        }
      }
    }
    if (n == 1) {  // a lone marker: distance to the point
      int i0, i1, j0, j1;
      centre_range(g, 0, X[0] - band, X[0] + band, i0, i1);
      centre_range(g, 1, Y[0] - band, Y[0] + band, j0, j1);
      i0 = std::max(i0, w.i0), i1 = std::min(i1, w.i1), j0 = std::max(j0, rlo), j1 = std::min(j1, rhi);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          double& c = d2_at(i, j);
          c = std::min(c, seg_dist2(g.xc(i), g.yc(j), X[0], Y[0], X[0], Y[0]));
        }
    }
    // The inside by crossing parity along each row (inside_flags' rule), then phi.
    std::vector<std::vector<double>> cross(std::size_t(rhi - rlo + 1));  // empty without an inside
    if (inside)
      for (const std::uint32_t k : bins.links[std::size_t(blk)]) add_crossings(X, Y, g, k, rlo, rhi, cross);
    for (int j = rlo; j <= rhi; ++j) {
      auto& c = cross[std::size_t(j - rlo)];
      std::sort(c.begin(), c.end());
      std::size_t m = 0;
      for (int i = w.i0; i <= w.i1; ++i) {
        const double x = g.xc(i);
        while (m < c.size() && c[m] < x) ++m;
        const double d = std::sqrt(d2_at(i, j));
        phi[g.cell(i, j)] = (inside && (m & 1)) ? -d : d;
      }
    }
  }
}

CellWindow whole_grid(const Grid& g) {
  return {-g.ghost, g.cells[0] + g.ghost - 1, -g.ghost, g.cells[1] + g.ghost - 1};
}

}  // namespace

void signed_distance(const Front& f, const Grid& g, std::vector<double>& phi, double band_cells) {
  std::vector<double> X, Y;
  const bool inside = distance_points(f, X, Y);
  signed_distance_in(X, Y, inside, g, phi, band_cells, whole_grid(g));
}

CellWindow signed_distance_near(const Front& f, const Grid& g, std::vector<double>& phi, double band_cells) {
  phi.resize(g.cell_count());
  if (f.size() == 0) return {};  // an empty window
  std::vector<double> X, Y;
  const bool inside = distance_points(f, X, Y);
  const double reach = band_cells * g.hmin() + g.hmin();
  const auto [x0, x1] = std::minmax_element(X.begin(), X.end());
  const auto [y0, y1] = std::minmax_element(Y.begin(), Y.end());
  CellWindow w;
  centre_range(g, 0, *x0 - reach, *x1 + reach, w.i0, w.i1);
  centre_range(g, 1, *y0 - reach, *y1 + reach, w.j0, w.j1);
  if (w.i0 > w.i1 || w.j0 > w.j1) return {};  // the front lies beyond the grid's reach
  signed_distance_in(X, Y, inside, g, phi, band_cells, w);
  return w;
}

void nearest_marker_levelset(const Front& f, const Grid& g, std::vector<double>& phi,
                             double band_cells) {
  const double band = band_cells * g.hmin();
  std::vector<double> X, Y;
  const bool inside = distance_points(f, X, Y);
  const bool closed = inside;  // the outline of a body is closed
  const std::size_t n = X.size();
  // Unit normal at each marker: mean of the unit normals of its links.
  std::vector<double> nx(n, 0.0), ny(n, 0.0);
  const std::size_t links = closed ? n : (n ? n - 1 : 0);
  for (std::size_t k = 0; k < links; ++k) {
    const std::size_t l = (k + 1) % n;
    const double dx = X[l] - X[k], dy = Y[l] - Y[k];
    const double len = std::hypot(dx, dy);
    if (len == 0) continue;
    nx[k] += dy / len;
    ny[k] -= dx / len;
    nx[l] += dy / len;
    ny[l] -= dx / len;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double len = std::hypot(nx[k], ny[k]);
    if (len > 0) {
      nx[k] /= len;
      ny[k] /= len;
    }
  }
  std::vector<double> d2(g.cell_count(), std::numeric_limits<double>::infinity());
  std::vector<long> near(g.cell_count(), -1);
  for (std::size_t k = 0; k < n; ++k) {
    int i0, i1, j0, j1;
    centre_range(g, 0, X[k] - band, X[k] + band, i0, i1);
    centre_range(g, 1, Y[k] - band, Y[k] + band, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = g.cell(i, j);
        const double dx = g.xc(i) - X[k], dy = g.yc(j) - Y[k];
        const double r2 = dx * dx + dy * dy;
        if (r2 < d2[c] && r2 <= band * band) {
          d2[c] = r2;
          near[c] = static_cast<long>(k);
        }
      }
  }
  phi.resize(g.cell_count());
  std::vector<char> in;
  const CellWindow all = whole_grid(g);
  if (inside) inside_flags(X, Y, g, all, in);
  for (int j = -g.ghost; j < g.cells[1] + g.ghost; ++j)
    for (int i = -g.ghost; i < g.cells[0] + g.ghost; ++i) {
      const std::size_t c = g.cell(i, j);
      const long k = near[c];
      if (k >= 0 && inside) {
        phi[c] = nx[k] * (g.xc(i) - X[k]) + ny[k] * (g.yc(j) - Y[k]);
      } else if (k >= 0) {
        phi[c] = std::sqrt(d2[c]);
      } else {
        phi[c] = (inside && in[window_index(all, i, j)]) ? -band : band;
      }
    }
}

double polygon_area(const Front& f) {
  if (!has_inside(f)) return 0.0;
  std::vector<double> X, Y;
  closed_outline(f, X, Y);
  double a = 0;
  const std::size_t n = X.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    a += X[k] * Y[l] - X[l] * Y[k];
  }
  return f.ends_on_axis ? 0.25 * a : 0.5 * a;
}

double front_length(const Front& f) {
  double s = 0;
  const std::size_t n = f.size();
  for (std::size_t k = 0; k < f.link_count(); ++k) {
    const std::size_t l = (k + 1) % n;
    s += std::hypot(f.x[l] - f.x[k], f.y[l] - f.y[k]);
  }
  return s;
}

long self_crossings(const Front& f) {
  const std::size_t n = f.size(), links = f.link_count();
  if (links < 3) return 0;
  // Links in order of their lower x; each is tested against those that start before its
  // upper x (a sweep: a folded crack of 8500 markers in well under a second).
  std::vector<std::size_t> order(links);
  for (std::size_t k = 0; k < links; ++k) order[k] = k;
  auto x0 = [&](std::size_t k) { return std::min(f.x[k], f.x[(k + 1) % n]); };
  auto x1 = [&](std::size_t k) { return std::max(f.x[k], f.x[(k + 1) % n]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x0(a) < x0(b); });
  auto side = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (f.x[b] - f.x[a]) * (f.y[c] - f.y[a]) - (f.y[b] - f.y[a]) * (f.x[c] - f.x[a]);
  };
  long count = 0;
  for (std::size_t u = 0; u < links; ++u) {
    const std::size_t i = order[u], i1 = (i + 1) % n;
    const double ylo = std::min(f.y[i], f.y[i1]), yhi = std::max(f.y[i], f.y[i1]), xhi = x1(i);
    for (std::size_t v = u + 1; v < links && x0(order[v]) <= xhi; ++v) {
      const std::size_t j = order[v], j1 = (j + 1) % n;
      if (j1 == i || i1 == j) continue;  // neighbours share a marker
      if (std::max(f.y[j], f.y[j1]) < ylo || std::min(f.y[j], f.y[j1]) > yhi) continue;
      const double d1 = side(j, j1, i), d2 = side(j, j1, i1), d3 = side(i, i1, j), d4 = side(i, i1, j1);
      count += ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
    }
  }
  return count;
}

double levelset_area(const std::vector<double>& phi, const Grid& g, double width_cells) {
  const double eps = width_cells * g.hmin();
  double a = 0;
  for (int j = 0; j < g.cells[1]; ++j)
    for (int i = 0; i < g.cells[0]; ++i) a += heaviside(-phi[g.cell(i, j)], eps);
  return a * g.h(0) * g.h(1);
}

void clip_to_grid_box(const Grid& g, std::vector<double>& x, std::vector<double>& y) {
  for (int axis = 0; axis < 2 && !x.empty(); ++axis) {
    clip_side(x, y, axis, g.lower[axis], 1.0);
    if (!x.empty()) clip_side(x, y, axis, g.upper[axis], -1.0);
  }
}

bool point_inside(const Front& f, double x, double y) {
  if (!has_inside(f)) return false;
  std::vector<double> X, Y;
  closed_outline(f, X, Y);
  bool in = false;
  const std::size_t n = X.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    if ((Y[k] <= y) == (Y[l] <= y)) continue;
    const double xc = X[k] + (y - Y[k]) * (X[l] - X[k]) / (Y[l] - Y[k]);
    if (xc > x) in = !in;
  }
  return in;
}

}  // namespace crater
