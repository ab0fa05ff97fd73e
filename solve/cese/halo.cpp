// The serial halo exchange: one block, the whole grid. Today's only implementation.
#include "solve/cese/halo.hpp"

#include "core/errors.hpp"

namespace crater::cese {

SerialHalo::SerialHalo(const Grid& grid, std::shared_ptr<const Physics> physics,
                       const Boundaries& sides)
    : grid_(grid), sides_(sides), boundary_(grid, std::move(physics), sides) {
  if (!grid_.whole())
    throw InputError("cese: the serial halo exchange needs the whole grid as one block (this block "
                     "starts at cell (" + std::to_string(grid_.block.offset[0]) + ", " +
                     std::to_string(grid_.block.offset[1]) + ") of a larger grid)");
}

namespace {

// Ghost layer k of a periodic side copies, along the side's normal, the interior layer k
// in from the opposite side.
int wrapped(const Grid& g, int side, int k) {
  const int n = g.cells[side / 2];
  return side % 2 == 0 ? n - k : k - 1;
}
int ghost(const Grid& g, int side, int k) {
  return side % 2 == 0 ? -k : g.cells[side / 2] - 1 + k;
}

}  // namespace

// x sides over the interior rows, then y sides over the full padded width (corners); per
// position the lower side before the upper one, layer by layer, as the fill always did.
void SerialHalo::exchange(Level& L) {
  const int n[2] = {grid_.cells[0], grid_.cells[1]};
  const int g = grid_.ghost;
  const std::size_t nc = L.U.size();
  auto put = [&](int side, int k, int pos) {
    if (sides_[side].kind != Boundary::periodic) return boundary_.fill(L, side, k, pos);
    const bool x = side < 2;
    const int gn = ghost(grid_, side, k), sn = wrapped(grid_, side, k);
    const std::size_t pg = x ? grid_.cell(gn, pos) : grid_.cell(pos, gn);
    const std::size_t ps = x ? grid_.cell(sn, pos) : grid_.cell(pos, sn);
    for (std::size_t c = 0; c < nc; ++c) {
      L.U[c][pg] = L.U[c][ps];
      L.Ux[c][pg] = L.Ux[c][ps];
      L.Uy[c][pg] = L.Uy[c][ps];
    }
  };
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n[1]; ++j)
    for (int k = 1; k <= g; ++k) put(0, k, j), put(1, k, j);
#pragma omp parallel for schedule(static)
  for (int i = -g; i < n[0] + g; ++i)
    for (int k = 1; k <= g; ++k) put(2, k, i), put(3, k, i);
}

void SerialHalo::exchange(std::vector<char>& red) {
  const int n[2] = {grid_.cells[0], grid_.cells[1]};
  const int g = grid_.ghost;
  auto put = [&](int side, int k, int pos) {
    if (sides_[side].kind != Boundary::periodic) return boundary_.fill_reduced(red, side, k, pos);
    const bool x = side < 2;
    const int gn = ghost(grid_, side, k), sn = wrapped(grid_, side, k);
    red[x ? grid_.cell(gn, pos) : grid_.cell(pos, gn)] = red[x ? grid_.cell(sn, pos) : grid_.cell(pos, sn)];
  };
  for (int j = 0; j < n[1]; ++j)
    for (int k = 1; k <= g; ++k) put(0, k, j), put(1, k, j);
  for (int i = -g; i < n[0] + g; ++i)
    for (int k = 1; k <= g; ++k) put(2, k, i), put(3, k, i);
}

// Vertex ghosts: a periodic side's ghost layer k is vertex k in from the opposite side
// (the vertices on the two periodic sides are the same points).
void SerialHalo::exchange_velocity(std::vector<double>& u, std::vector<double>& v) {
  const int n[2] = {grid_.cells[0], grid_.cells[1]};
  const int g = grid_.ghost;
  auto put = [&](int side, int k, int pos) {
    if (sides_[side].kind != Boundary::periodic) return boundary_.fill_velocity(u, v, side, k, pos);
    const bool x = side < 2, lower = side % 2 == 0;
    const int m = n[side / 2], gn = lower ? -k : m + k, sn = lower ? m - k : k;
    const std::size_t pg = x ? grid_.node(gn, pos) : grid_.node(pos, gn);
    const std::size_t ps = x ? grid_.node(sn, pos) : grid_.node(pos, sn);
    u[pg] = u[ps], v[pg] = v[ps];
  };
  for (int j = 0; j <= n[1]; ++j)
    for (int k = 1; k <= g; ++k) put(0, k, j), put(1, k, j);
  for (int i = -g; i <= n[0] + g; ++i)
    for (int k = 1; k <= g; ++k) put(2, k, i), put(3, k, i);
}

}  // namespace crater::cese
