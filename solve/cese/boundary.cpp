// Ghost centres on the domain's physical sides, for the V <- C half step. Only centres need
// ghosts: a new centre uses the vertices of its own cell, all of which are in the domain,
// while a boundary vertex uses the centres on both sides of it. U_t of ghosts comes from
// the physics in the next half step like any other point, so no boundary flux loses its
// dt/4 U_t term.
#include "solve/cese/boundary.hpp"

#include <stdexcept>

#include "core/errors.hpp"

namespace crater::cese {

BoundaryFill::BoundaryFill(const Grid& grid, std::shared_ptr<const Physics> physics,
                           const Boundaries& sides)
    : grid_(grid), physics_(std::move(physics)), sides_(sides), nc_(physics_->components()) {
  inflow_U_.assign(4, std::vector<double>(nc_, 0.0));
  for (int s = 0; s < 4; ++s) {
    if (sides_[s].kind != Boundary::inflow) continue;
    if (int(sides_[s].inflow_primitive.size()) != int(physics_->primitive_names().size()))
      throw InputError("cese: inflow side " + std::to_string(s) + " needs " +
                       std::to_string(physics_->primitive_names().size()) +
                       " primitive values");
    physics_->to_conserved(sides_[s].inflow_primitive.data(), inflow_U_[s].data());
  }
}

int BoundaryFill::ghost_index(int side, int k) const {
  return side % 2 == 0 ? -k : grid_.cells[side / 2] - 1 + k;
}

int BoundaryFill::source_index(int side, int k) const {
  const int n = grid_.cells[side / 2];
  const bool lower = side % 2 == 0;
  const Boundary kind = sides_[side].kind;
  if (kind == Boundary::outflow || kind == Boundary::inflow) return lower ? 0 : n - 1;
  return lower ? k - 1 : n - k;  // mirror image
}

std::size_t BoundaryFill::at(int side, int normal, int pos) const {
  return side < 2 ? grid_.cell(normal, pos) : grid_.cell(pos, normal);
}

void BoundaryFill::fill(Level& L, int side, int k, int pos) const {
  const int axis = side / 2;
  const std::size_t pg = at(side, ghost_index(side, k), pos);
  const std::size_t ps = at(side, source_index(side, k), pos);
  switch (sides_[side].kind) {
    case Boundary::mirror:
    case Boundary::axis:
    case Boundary::slip_wall:
    case Boundary::clamped_wall:
      // Reflection normal to the side: odd components flip, and so does the derivative
      // along the normal of each component relative to the component. A clamped wall's
      // image is rotated instead of reflected: a component's sign is its parity under both
      // mirrors (both momenta odd, the shear stress even).
      for (int c = 0; c < nc_; ++c) {
        const double par = sides_[side].kind == Boundary::clamped_wall
                               ? double(physics_->parity(c, axis) * physics_->parity(c, 1 - axis))
                               : double(physics_->parity(c, axis));
        L.U[c][pg] = par * L.U[c][ps];
        if (axis == 0) {
          L.Ux[c][pg] = -par * L.Ux[c][ps];
          L.Uy[c][pg] = par * L.Uy[c][ps];
        } else {
          L.Ux[c][pg] = par * L.Ux[c][ps];
          L.Uy[c][pg] = -par * L.Uy[c][ps];
        }
      }
      break;
    case Boundary::outflow:
      for (int c = 0; c < nc_; ++c) {
        L.U[c][pg] = L.U[c][ps];
        L.Ux[c][pg] = L.Ux[c][ps];
        L.Uy[c][pg] = L.Uy[c][ps];
      }
      break;
    case Boundary::inflow:
      for (int c = 0; c < nc_; ++c) {
        L.U[c][pg] = inflow_U_[side][c];
        L.Ux[c][pg] = 0.0;
        L.Uy[c][pg] = 0.0;
      }
      break;
    case Boundary::periodic:
      throw std::logic_error("cese: a periodic side has no physical boundary rule");
  }
}

void BoundaryFill::fill_reduced(std::vector<char>& red, int side, int k, int pos) const {
  const std::size_t pg = at(side, ghost_index(side, k), pos);
  red[pg] = sides_[side].kind == Boundary::inflow ? 0 : red[at(side, source_index(side, k), pos)];
}

void BoundaryFill::fill_velocity(std::vector<double>& u, std::vector<double>& v, int side, int k,
                                 int pos) const {
  const int n = grid_.cells[side / 2];
  const bool lower = side % 2 == 0;
  const Boundary kind = sides_[side].kind;
  const bool mirror = is_wall_like(kind);
  if (kind == Boundary::periodic)
    throw std::logic_error("cese: a periodic side has no physical boundary rule");
  const int gn = lower ? -k : n + k;
  const int sn = mirror ? (lower ? k : n - k) : (lower ? 0 : n);
  const std::size_t pg = side < 2 ? grid_.node(gn, pos) : grid_.node(pos, gn);
  const std::size_t ps = side < 2 ? grid_.node(sn, pos) : grid_.node(pos, sn);
  std::vector<double>& normal = side < 2 ? u : v;
  std::vector<double>& tangential = side < 2 ? v : u;
  normal[pg] = mirror ? -normal[ps] : normal[ps];
  tangential[pg] = kind == Boundary::clamped_wall ? -tangential[ps] : tangential[ps];
}

}  // namespace crater::cese
