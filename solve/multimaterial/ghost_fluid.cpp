// The modified ghost-fluid coupling (MGFM, Liu, Khoo & Yeo, JCP 190 (2003) 651): every
// vertex outside a material's region but within band_cells of it gets, for that material,
// the interface state of a local Riemann problem normal to the interface
// (interface_riemann.hpp), computed from the material's own state probed 1.5 h inside its
// interface and the state of the material across (contact) or none (free surface/void).
//
// Free surfaces (void, or a contact that separated) are by default filled by reflection
// ([interfaces] free_surface = "mirror"): the ghost takes the state at its image point
// x - 2 phi n with the normal and shear tractions odd and the rest even, so the traction
// vanishes at the surface whatever the stress gradient inside. The Riemann alternative
// ("riemann": the constant acoustic free-surface state u* = u_A - sigma_A/Z_A of the state
// probed 1.5 h inside) accelerates a surface wherever the probed stress is not zero (a
// residual stress, a gradient) and gained 22 % of the initial kinetic energy on the coarse
// Taylor cylinder, against 10 % by reflection (runs/taylor, pipelines/multimaterial).
//
// The interface problem is acoustic by default ([interfaces] riemann = "acoustic"), or
// "nonlinear": each side's elastic-plastic wave curve, the shock Hugoniot in compression and
// the release isentrope in expansion (InterfacePhysics::wave), and the ghost's density from
// that wave. At 6 km/s Al on Al the acoustic line with Z = rho c_L puts the contact stress
// at 52 GPa where the Hugoniot gives 76 GPa (unit test multimaterial.NonlinearRiemann).
//
// Admissibility: a ghost whose state is not admissible for its material (the reflection of
// a state compressed to tens of GPa is a tension far beyond the EOS's range) takes the
// interface state of the Riemann problem instead, and if that is not admissible either,
// the probed state with the interface velocity. Each such repair is counted and reported.
//
// Why once per full step suffices (no per-half-step hook in cese::Solver): a full step
// C <- V, V <- C moves information one cell per axis, so a real vertex's new state reads
// old vertices at most one cell away in each axis (distance <= sqrt(2) h); every such
// vertex outside the region lies in the band (>= 2.5 h, default 4 h) and holds its ghost
// state; the ghost centres of the half step are formed by the scheme from those vertices.
// Beyond the band a material holds a dormant state (reference density at rest, zero
// stress), which never reaches its real region within a step.
#include <cmath>

#include "core/levelset.hpp"
#include "solve/multimaterial/coupling.hpp"
#include "solve/multimaterial/interface_riemann.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

namespace {

class GhostFluidCoupling final : public InterfaceCoupling {
 public:
  GhostFluidCoupling(const Scene& scene, const Grid& grid)
      : grid_(grid), band_cells_(scene.interfaces.band_cells), friction_(scene.interfaces.friction),
        separation_(scene.interfaces.separation), mirror_free_(scene.interfaces.free_surface == "mirror"),
        nonlinear_(scene.interfaces.riemann == "nonlinear"), thin_voids_(scene.cracks.enabled) {}

  std::string name() const override { return "ghost_fluid"; }
  double interface_power(std::size_t k) const override { return k < power_.size() ? power_[k] : 0.0; }
  double interface_force_y(std::size_t k) const override { return k < force_y_.size() ? force_y_[k] : 0.0; }

  CouplingCounts fill(std::vector<Material>& mats) override {
    CouplingCounts n;
    power_.assign(mats.size(), 0.0);
    force_y_.assign(mats.size(), 0.0);
    for (std::size_t k = 0; k < mats.size(); ++k) fill_material(mats, k, n);
    return n;
  }

 private:
  void fill_material(std::vector<Material>& mats, std::size_t k, CouplingCounts& n);
  // 0: no thin void there; 1: the crack's faces apart (no traction); 2: in contact.
  int thin_void_ghost(const Material& m, int i, int j, double contact_gap, double* out) const;

  Grid grid_;
  double band_cells_, friction_;
  bool separation_, mirror_free_, nonlinear_;
  bool thin_voids_;  // scenes with cracks: thin_void_ghost (others keep the mirror there)
  std::vector<double> power_;  // per material, from the last fill
  std::vector<double> force_y_;  // likewise, the tractions' axial force
};

// Whether the state U carries the pressure p its primitive asked for: an EOS with a tensile
// limit holds no more tension than its cutoff, and a mirror ghost whose odd pressure lies
// beyond it would leave the surface loaded (at 1 km/s, Al on Al, 0.4 mm, a 2 GPa cutoff:
// the mirror ghosts held -2 GPa against -8 GPa and the energy grew fivefold in 2 us).
bool holds_pressure(const Physics& ph, const double* U, double p) {
  double w[kMaxComponents];
  ph.to_primitive(U, w);
  return std::fabs(w[3] - p) <= 1e-9 * std::fabs(p) + 1e-3;
}

bool admissible(const Physics& ph, const double* U) {
  const double* pu[kMaxComponents];
  for (int c = 0; c < ph.components(); ++c) pu[c] = U + c;
  return ph.first_inadmissible(1, pu) < 0;
}

void GhostFluidCoupling::fill_material(std::vector<Material>& mats, std::size_t k, CouplingCounts& n) {
  Material& m = mats[k];
  const Grid& g = grid_;
  const double h = g.hmin(), band = band_cells_ * h;
  const double probe_depth = 1.5 * h, contact_gap = 0.5 * h;
  const InterfacePhysics& A = *m.iface;
  const int nc = A.components();
  auto& V = m.solver->vertices();
  double Ud[kMaxComponents];
  m.physics->to_conserved(m.dormant.data(), Ud);
  long contacts = 0, frees = 0, repaired = 0, acoustic = 0;
  // The interface power on m as a level-set surface integral, sum of t.u* delta(phi) dV over
  // the contact ghosts within the budgets' Heaviside width: the same smoothing as the
  // budgets' content. Each side's ghosts add their sum to their own material and take it
  // from the one across, so that what one gives the other receives exactly, and the two
  // sides together sample the whole smoothed delta, whose discrete sum is one wherever the
  // interface lies between two vertices. (One side at twice the weight ranged from 0.33 to
  // 1.65 of the power as a planar contact crossed a cell, unit test InterfacePower; each
  // side's sum kept to itself missed the other's by 11 % of the energy of a sliding contact
  // in 10 us.) Exact where the two fronts coincide; where they drift apart by a little the
  // sums no longer add to one: impact-1d's fronts overlap by 0.02 h and its power runs 1.1 %
  // high, dipping to 0.34 in a step where a vertex lies between them (a sum over the pair's
  // mid-surface fixed both but held back more of the spall scene's energy: multimaterial
  // README).
  const int nm = int(mats.size());
  const double eps = kHeavisideWidthCells * h;
  std::vector<double> mx(std::size_t(g.cells[0] + 1));
  for (int i = 0; i <= g.cells[0]; ++i) mx[std::size_t(i)] = se_moment(g, 0, i);
  // Per row, then summed in row order: the same sums whatever the threads and their
  // schedule (a reduction over the dynamic schedule differed by 1e-13 from run to run).
  std::vector<double> row_power(std::size_t(g.cells[1] + 1) * std::size_t(nm), 0.0);
  std::vector<double> row_force(row_power.size(), 0.0);
  m.free_ghost.assign(g.node_count(), 0);
  // Writes only vertices outside m's region and reads only vertices inside it (probes),
  // so the order of the vertices does not matter and threads give the same result.
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : contacts, frees, repaired, acoustic)
  for (int j = 0; j <= g.cells[1]; ++j) {
    double* power = row_power.data() + std::size_t(j) * std::size_t(nm);
    double* force = row_force.data() + std::size_t(j) * std::size_t(nm);
    double wa[kMaxComponents], wb[kMaxComponents], wg[kMaxComponents], U[kMaxComponents];
    for (int i = 0; i <= g.cells[0]; ++i) {
      const std::size_t p = g.node(i, j);
      const double ph = m.phi[p];
      if (ph <= 0.0) continue;
      auto put = [&](const double* Uv) {
        for (int c = 0; c < nc; ++c) V.U[c][p] = Uv[c], V.Ux[c][p] = 0.0, V.Uy[c][p] = 0.0;
      };
      // Beyond the band the dormant state: only where the last step may have marched (the
      // rest still holds it), which took 9-15 % of a Taylor step as a whole-grid reset.
      if (ph >= band) {
        if (m.solver->may_have_marched(i, j)) put(Ud);
        continue;
      }
      if (thin_voids_) {
        const int thin = thin_void_ghost(m, i, j, contact_gap, wg);
        if (thin > 0) {
          m.physics->to_conserved(wg, U);
          put(U);
          (thin == 2 ? contacts : frees) += 1;
          continue;
        }
      }
      double nx = (m.phi[g.node(i + 1, j)] - m.phi[g.node(i - 1, j)]) / (2 * g.h(0));
      double ny = (m.phi[g.node(i, j + 1)] - m.phi[g.node(i, j - 1)]) / (2 * g.h(1));
      const double nn = std::hypot(nx, ny);
      if (!(nn > 1e-6)) { put(Ud); continue; }
      nx /= nn, ny /= nn;
      const double x = g.xn(i), y = g.yn(j);
      const double xi = x - ph * nx, yi = y - ph * ny;  // interface point
      if (!probe(g, m, xi - probe_depth * nx, yi - probe_depth * ny, wa)) { put(Ud); continue; }
      const FaceState fa = A.face(wa, nx, ny);
      // The nearest other material at the interface point: contact if its front is there.
      int other = -1;
      double gap = contact_gap;
      for (std::size_t q = 0; q < mats.size(); ++q) {
        if (q == k) continue;
        const double d = phi_at(g, mats[q], xi, yi);
        if (d < gap) gap = d, other = int(q);
      }
      InterfaceState st;
      WaveEnd end;
      bool have_end = false, in_contact = false;
      const SideState sa{&A, wa, fa, nx, ny};
      if (other >= 0) {
        const Material& b = mats[std::size_t(other)];
        const double dist = std::max(gap, 0.0) + probe_depth;
        if (probe(g, b, xi + dist * nx, yi + dist * ny, wb)) {
          if (nonlinear_) {
            const SideState sb{b.iface.get(), wb, b.iface->face(wb, -nx, -ny), -nx, -ny};
            have_end = contact_nonlinear(sa, sb, friction_, separation_, st, end);
          }
          if (!have_end) {
            if (nonlinear_) ++acoustic;
            st = contact(fa, b.iface->face(wb, nx, ny), friction_, separation_);
          }
          in_contact = st.contact;
        }
      }
      if (other < 0 || (!in_contact && !have_end)) {
        if (nonlinear_) {
          have_end = free_surface_nonlinear(sa, st, end);
          if (!have_end) ++acoustic, st = free_surface(fa);
        } else {
          st = free_surface(fa);
        }
      }
      if (in_contact) ++contacts; else ++frees;
      if (in_contact && ph < eps) {
        const double delta = (1.0 + std::cos(M_PI * ph / eps)) / (2.0 * eps);
        const double dA = delta * mx[std::size_t(i)] * se_moment(g, 1, j);
        const double P = dA * (st.sigma * st.u + st.tau * st.ut);
        power[k] += P;
        power[other] -= P;
        // The traction on m, sigma n + tau t with t = (-n_y, n_x) (the ghosts' velocity
        // u n + u_t t), in z.
        const double F = dA * (st.sigma * ny + st.tau * nx);
        force[k] += F;
        force[other] -= F;
      }
      if (!in_contact) m.free_ghost[p] = 1;
      // The state of the interface problem: A's probed state with the interface's normal
      // velocity and traction, its tangential velocity and shear traction.
      auto interface_ghost = [&](double* out) {
        if (have_end) A.with_wave(wa, nx, ny, st.u, st.ut, st.sigma, st.tau, end, out);
        else A.with_traction(wa, nx, ny, st.u, st.ut, st.sigma, st.tau, out);
      };
      bool mirrored = false;
      if (!in_contact && mirror_free_) {
        // Free surface by reflection of the image point's state (see the file comment).
        double wi[kMaxComponents];
        if (!probe(g, m, x - 2 * ph * nx, y - 2 * ph * ny, wi)) { put(Ud); continue; }
        A.reflected(wi, nx, ny, wg);
        mirrored = true;
      } else {
        interface_ghost(wg);
      }
      m.physics->to_conserved(wg, U);
      if (!admissible(*m.physics, U) || !holds_pressure(*m.physics, U, wg[3])) {
        ++repaired;
        if (mirrored) {
          interface_ghost(wg);
          m.physics->to_conserved(wg, U);
        }
        if (!admissible(*m.physics, U)) {
          for (int c = 0; c < A.primitives(); ++c) wg[c] = wa[c];
          wg[1] = st.u * nx - st.ut * ny;
          wg[2] = st.u * ny + st.ut * nx;
          m.physics->to_conserved(wg, U);
        }
      }
      put(U);
    }
  }
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int q = 0; q < nm; ++q) {
      power_[std::size_t(q)] += row_power[std::size_t(j) * std::size_t(nm) + std::size_t(q)];
      force_y_[std::size_t(q)] += row_force[std::size_t(j) * std::size_t(nm) + std::size_t(q)];
    }
  n.contact += contacts;
  n.free += frees;
  n.repaired += repaired;
  n.acoustic += acoustic;
}

// A ghost vertex with its own material on two opposite sides (i - 1 and i + 1, or j - 1 and
// j + 1) lies in a void thinner than two cells: a crack that has just opened, or one whose
// faces close again. No mirror image serves both faces (a mirror of one face pushed the
// other: at spall-1d's first crack the dormant state at rest that such vertices had taken
// threw the faces at +-400 m/s off their speed). It takes the mean state of its
// neighbours inside, along the normal in which the level set falls off most steeply on
// both sides (the most negative curvature of phi), with no traction across the void while
// the crack is open. Where its faces have come within contact_gap of each other (or
// crossed), the two sides' mean states meet in the contact problem of two bodies: in
// compression the ghost carries its traction and velocity (the faces touch, they do not
// pass through each other), in tension they separate again (never welded).
int GhostFluidCoupling::thin_void_ghost(const Material& m, int i, int j, double contact_gap, double* out) const {
  const Grid& g = grid_;
  const auto& phi = m.phi;
  auto in = [&](int a, int b) { return phi[g.node(a, b)] < 0.0; };
  const bool across_x = i > 0 && i < g.cells[0] && in(i - 1, j) && in(i + 1, j);
  const bool across_y = j > 0 && j < g.cells[1] && in(i, j - 1) && in(i, j + 1);
  if (!across_x && !across_y) return 0;
  const InterfacePhysics& A = *m.iface;
  const auto& V = m.solver->vertices();
  const int nc = A.components(), nw = A.primitives();
  const double p0 = phi[g.node(i, j)];
  const double hx = g.h(0), hy = g.h(1);
  const double pxx = (phi[g.node(i + 1, j)] - 2 * p0 + phi[g.node(i - 1, j)]) / (hx * hx);
  const double pyy = (phi[g.node(i, j + 1)] - 2 * p0 + phi[g.node(i, j - 1)]) / (hy * hy);
  const double pxy = (phi[g.node(i + 1, j + 1)] - phi[g.node(i + 1, j - 1)] - phi[g.node(i - 1, j + 1)] +
                      phi[g.node(i - 1, j - 1)]) / (4 * hx * hy);
  // The eigenvector of the smaller eigenvalue of the Hessian.
  const double tr = pxx + pyy, disc = std::sqrt(std::max(0.25 * (pxx - pyy) * (pxx - pyy) + pxy * pxy, 0.0));
  const double lmin = 0.5 * tr - disc;
  double nx = pxy, ny = lmin - pxx;
  if (std::hypot(nx, ny) < 1e-12 * (std::fabs(tr) + disc)) nx = lmin - pyy, ny = pxy;
  double nn = std::hypot(nx, ny);
  if (!(nn > 0.0)) nx = across_y ? 0.0 : 1.0, ny = across_y ? 1.0 : 0.0, nn = 1.0;
  nx /= nn, ny /= nn;
  // The mean of the neighbours inside, and of each side's (behind and ahead along n).
  double mean[kMaxComponents] = {}, side[2][kMaxComponents] = {}, U[kMaxComponents], w[kMaxComponents];
  int count = 0, sides[2] = {0, 0};
  for (int b = std::max(j - 1, 0); b <= std::min(j + 1, g.cells[1]); ++b)
    for (int a = std::max(i - 1, 0); a <= std::min(i + 1, g.cells[0]); ++a) {
      if (!in(a, b)) continue;
      const std::size_t q = g.node(a, b);
      for (int c = 0; c < nc; ++c) U[c] = V.U[c][q];
      m.physics->to_primitive(U, w);
      for (int c = 0; c < nw; ++c) mean[c] += w[c];
      ++count;
      const double along = (a - i) * hx * nx + (b - j) * hy * ny;
      if (along == 0.0) continue;
      const int k = along > 0.0;
      for (int c = 0; c < nw; ++c) side[k][c] += w[c];
      ++sides[k];
    }
  if (count == 0) return 0;
  for (int c = 0; c < nw; ++c) mean[c] /= count;
  const double un = mean[1] * nx + mean[2] * ny, ut = -mean[1] * ny + mean[2] * nx;
  // The opening between the faces along n, from the two neighbours across: each lies
  // -phi inside its face, and they lie 2 h |n_axis| apart along n.
  double opening = 1e300;
  if (across_x) opening = std::min(opening, 2 * hx * std::fabs(nx) + phi[g.node(i - 1, j)] + phi[g.node(i + 1, j)]);
  if (across_y) opening = std::min(opening, 2 * hy * std::fabs(ny) + phi[g.node(i, j - 1)] + phi[g.node(i, j + 1)]);
  if (opening < contact_gap && sides[0] > 0 && sides[1] > 0) {
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < nw; ++c) side[k][c] /= sides[k];
    // Side 0 behind the ghost along n, side 1 ahead: n points from 0 to 1.
    const InterfaceState st = contact(A.face(side[0], nx, ny), A.face(side[1], nx, ny), friction_, true);
    if (st.contact) {
      A.with_traction(mean, nx, ny, st.u, ut, st.sigma, st.tau, out);
      return 2;
    }
  }
  A.with_traction(mean, nx, ny, un, ut, 0.0, 0.0, out);
  return 1;
}

}  // namespace

std::unique_ptr<InterfaceCoupling> make_coupling(const Scene& scene, const Grid& grid) {
  // [interfaces] coupling: the scene parser admits only the couplings built here.
  return std::make_unique<GhostFluidCoupling>(scene, grid);
}

}  // namespace crater::multimaterial
