#include "solve/multimaterial/cracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/levelset.hpp"
#include "solve/interfaces/crack_loops.hpp"
#include "solve/multimaterial/sampling.hpp"

namespace crater::multimaterial {

namespace {

// Recipients of a loop's content: the vertices inside the new surface within this many
// vertex steps of the failed vertex the loop was placed around, and farther (up to
// kHandOverMaxReach) while what they receive exceeds kHandOverShare of their own content
// (in budget weight, the lost area over theirs). A loop's 0.07 h^2 against some 10 h^2 at
// reach 2 never widens it; a merge that drops a sliver of material (up to the merge
// distance squared, 1.56 h^2) would otherwise add 15 % to the density of the few vertices
// beside a face.
constexpr int kHandOverReach = 2, kHandOverMaxReach = 6;
constexpr double kHandOverShare = 0.05;

bool can_fail(const Material& m) { return m.models.damage_model || m.models.void_model; }

std::string crack_name(const std::string& body, long id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ".crack%06ld", id);
  return body + buf;
}

}  // namespace

Cracks::Cracks(const Scene& scene, const Grid& grid, const SideRules& sides)
    : grid_(grid), sides_(sides), radius_(scene.cracks.nucleation_radius_cells * grid.hmin()),
      merge_distance_(scene.cracks.merge_distance_cells * grid.hmin()),
      spacing_(scene.fronts.spacing * grid.hmin()), shield_(scene.cracks.shield_cells * grid.hmin()),
      hand_over_(scene.cracks.hand_over) {
  for (const auto& b : scene.bodies) body_names_.push_back(b.name), body_cracks_.push_back(b.cracks);
}

long Cracks::cracks(const std::vector<Front>& fronts) const {
  return long(std::count_if(fronts.begin(), fronts.end(), [](const Front& f) { return f.crack; }));
}

// Vertices of the grid (not the ghost layer) inside a body that grows cracks (its [[body]]
// cracks) whose material has failed there, the middle of a cluster of failed vertices first
// (the most failed neighbours), then in row order: the first loop of a band that fails at
// once lies in its middle, and the rest of the band is shielded by it.
std::vector<Cracks::Candidate> Cracks::failed_vertices(const std::vector<Material>& mats,
                                                       const LevelSets& ls) const {
  const Grid& g = grid_;
  const int n0 = g.cells[0], n1 = g.cells[1];
  std::vector<Candidate> out;
  std::vector<char> flag(std::size_t(n0 + 1) * std::size_t(n1 + 1));
  for (const auto& m : mats) {
    if (!can_fail(m)) continue;
    const auto& V = m.solver->vertices();
    const int nc = m.physics->components();
    double U[kMaxComponents], w[kMaxComponents];
    std::fill(flag.begin(), flag.end(), 0);
    std::vector<Candidate> mine;
    for (int j = 0; j <= n1; ++j)
      for (int i = 0; i <= n0; ++i) {
        const std::size_t p = g.node(i, j);
        if (!(m.phi[p] < 0.0)) continue;
        for (int c = 0; c < nc; ++c) U[c] = V.U[c][p];
        m.physics->to_primitive(U, w);
        if (!m.iface->failed(w)) continue;
        flag[std::size_t(j) * std::size_t(n0 + 1) + std::size_t(i)] = 1;
        int best = -1;
        for (int b : m.bodies)
          if (ls.body(b)[p] < 0.0 && (best < 0 || ls.body(b)[p] < ls.body(best)[p])) best = b;
        if (best >= 0 && body_cracks_[std::size_t(best)]) mine.push_back({best, i, j, 0});
      }
    for (auto& c : mine)
      for (int jj = std::max(c.j - 1, 0); jj <= std::min(c.j + 1, n1); ++jj)
        for (int ii = std::max(c.i - 1, 0); ii <= std::min(c.i + 1, n0); ++ii)
          c.failed_neighbours += (ii != c.i || jj != c.j) && flag[std::size_t(jj) * std::size_t(n0 + 1) + std::size_t(ii)];
    std::stable_sort(mine.begin(), mine.end(),
                     [](const Candidate& a, const Candidate& b) { return a.failed_neighbours > b.failed_neighbours; });
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

// Whether the failed vertex at (x, y) is shielded: damaged material that a crack or the
// body's surface has already relieved (see shielded_by for "alongside").
bool Cracks::shielded(const std::vector<Front>& loops, const std::vector<const Front*>& surfaces, double x,
                      double y) const {
  const double h = grid_.hmin(), local = 2.0 * h;
  // Crack by crack (two parallel cracks make no elongated cloud together): alongside a
  // crack within the shield distance, or within two cells of its faces once it has opened
  // wide (the faces' cloud is straight there, the whole loop's is not).
  for (const auto& f : loops)
    if (shielded_by(f, x, y, shield_) || shielded_by(f, x, y, local)) return true;
  // Within two cells of the body's surface, alongside it: the surface carries no traction
  // across it, so the failed material there is no new crack, except where a crack comes
  // within the merge distance (its end grows on to the surface).
  for (const auto& f : loops)
    if (point_gap(f, x, y) < merge_distance_) return false;
  for (const Front* f : surfaces)
    if (shielded_by(*f, x, y, local)) return true;
  return false;
}

// Whether (x, y) lies alongside a front: its markers within the radius (with their images
// beyond a mirror side, where a crack goes on; a surface's markers on such a side left
// out) form an elongated cloud (variances at least 4 to 1) that passes the point at least
// half a cell to the side, stretches two cells at least and reaches to within half a cell
// of its projection both ways. A
// point on a crack's line in a gap of it, ahead of its end by half a cell or more, or beside
// a lone loop is not alongside: the crack grows there.
bool Cracks::shielded_by(const Front& f, double x, double y, double radius) const {
  if (!(radius > 0.0)) return false;
  const Grid& g = grid_;
  const double r2 = radius * radius, h = g.hmin(), on_wall = 1e-6 * h;
  std::vector<double> px, py;
  auto add = [&](double dx, double dy) {
    if (dx * dx + dy * dy <= r2) px.push_back(dx), py.push_back(dy);
  };
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double dx = f.x[k] - x, dy = f.y[k] - y;
    // A surface's markers on a wall side or on the axis: a face pressed against the side,
    // no surface (level_sets.cpp extends the body through it).
    if (!f.crack && ((sides_.mirror[0] && f.x[k] <= g.lower[0] + on_wall) || (sides_.mirror[1] && f.x[k] >= g.upper[0] - on_wall) ||
                     (sides_.mirror[2] && f.y[k] <= g.lower[1] + on_wall) || (sides_.mirror[3] && f.y[k] >= g.upper[1] - on_wall)))
      continue;
    add(dx, dy);
    if (sides_.mirror[0]) add(2 * g.lower[0] - f.x[k] - x, dy);
    if (sides_.mirror[1]) add(2 * g.upper[0] - f.x[k] - x, dy);
    if (sides_.mirror[2]) add(dx, 2 * g.lower[1] - f.y[k] - y);
    if (sides_.mirror[3]) add(dx, 2 * g.upper[1] - f.y[k] - y);
  }
  if (px.size() < 3) return false;
  const double n = double(px.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < px.size(); ++k) mx += px[k], my += py[k];
  mx /= n, my /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t k = 0; k < px.size(); ++k)
    sxx += (px[k] - mx) * (px[k] - mx), syy += (py[k] - my) * (py[k] - my), sxy += (px[k] - mx) * (py[k] - my);
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
  const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
  if (!(l1 > 4.0 * std::max(l2, 0.0))) return false;
  // The principal direction: the eigenvector of l1.
  double tx = sxy, ty = l1 - sxx;
  if (std::hypot(tx, ty) < 1e-12 * tr) tx = l1 - syy, ty = sxy;
  const double tn = std::hypot(tx, ty);
  if (!(tn > 0.0)) return false;
  tx /= tn, ty /= tn;
  // A point on the crack's line in a gap of it (no link within half a cell) fills the gap:
  // the gap at a mirror side between a crack and its image, or between two loops of a band
  // that fails at once. One on the line but by a face is beside the crack: it is the
  // failed material of the face that the crack's opening carries past the vertex.
  if (std::fabs(-mx * ty + my * tx) < 0.5 * h) {
    if (point_gap(f, x, y) >= 0.5 * h) return false;
  }
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < px.size(); ++k) {
    const double s = px[k] * tx + py[k] * ty;
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  // A piece of crack at least two cells long: the few markers of a small loop at the edge
  // of the radius make an elongated cloud too, across the crack (the spall crack of the
  // 6 km/s sphere at 0.1 mm stayed a dotted line of 0.13 mm pieces 0.27 mm apart, each
  // gap's failed vertices "beside" the arc of the next piece's end).
  if (hi - lo < 2.0 * h) return false;
  // Beside the crack's end within half a cell counts as beside it (the corner of a band);
  // half a cell or more ahead of it, as ahead (a kink of 45 degrees grows).
  return lo < 0.5 * h && hi > -0.5 * h;
}

namespace {

// The crack's inside in the grid weighted as the budgets weight content: its area, or in
// r-z its first moment about the axis (the integral of r dA, per radian, as se_moment).
double budget_area(const Front& f, const Grid& g) {
  // The part of it that lies in the grid (a crack beyond a mirror side is its image there).
  std::vector<double> X = f.x, Y = f.y;
  clip_to_grid_box(g, X, Y);
  double a = 0.0, m = 0.0;
  for (std::size_t k = 0; k < X.size(); ++k) {
    const std::size_t l = (k + 1) % X.size();
    const double c = X[k] * Y[l] - X[l] * Y[k];
    a += 0.5 * c;
    m += (X[k] + X[l]) * c / 6.0;
  }
  return g.axisymmetric() ? m : a;
}

double cracks_area(const std::vector<Front>& fronts, const std::string& body, const Grid& g) {
  double a = 0.0;
  for (const auto& f : fronts)
    if (f.crack && f.body == body) a += budget_area(f, g);
  return a;
}

}  // namespace

void Cracks::grow(std::vector<Front>& fronts, std::vector<Material>& mats, LevelSets& level_sets, double t) {
  const auto failed = failed_vertices(mats, level_sets);
  if (failed.empty()) return;
  std::vector<Candidate> nucleated;
  bool changed = false;
  std::vector<double> area_before(body_names_.size());
  for (std::size_t b = 0; b < body_names_.size(); ++b) area_before[b] = cracks_area(fronts, body_names_[b], grid_);
  for (std::size_t b = 0; b < body_names_.size(); ++b) {
    const std::string& body = body_names_[b];
    std::vector<Front> loops;
    std::vector<const Front*> surfaces;
    for (const auto& f : fronts)
      if (f.crack && f.body == body) loops.push_back(f);
      else if (f.body == body) surfaces.push_back(&f);
    const std::size_t placed = nucleated.size();
    for (const auto& c : failed) {
      if (c.body == int(b) && !shielded(loops, surfaces, grid_.xn(c.i), grid_.yn(c.j))) {
        nucleated.push_back(c);
        loops.push_back(crack_loop(crack_name(body, long(totals_.next_id)), body, grid_.xn(c.i), grid_.yn(c.j), radius_,
                                   spacing_, {{"nucleation_time", t}}));
        totals_.next_id += 1;
        totals_.nucleated += 1;
        // Joined at once, so that the next candidate sees the crack as it now stands (a
        // lone loop shields nothing; the row it starts does).
        totals_.joined += merge_all(loops, merge_distance_);
      }
    }
    if (nucleated.size() == placed) continue;
    changed = true;
    fronts.erase(std::remove_if(fronts.begin(), fronts.end(),
                                [&](const Front& f) { return f.crack && f.body == body; }),
                 fronts.end());
    for (auto& l : loops) fronts.push_back(std::move(l));
  }
  if (!changed) return;
  std::stable_sort(fronts.begin(), fronts.end(), [](const Front& a, const Front& b) { return a.name < b.name; });
  level_sets.project(fronts, mats);
  for (std::size_t b = 0; b < body_names_.size() && hand_over_; ++b) {
    const double grown = cracks_area(fronts, body_names_[b], grid_) - area_before[b];
    for (auto& m : mats)
      if (std::find(m.bodies.begin(), m.bodies.end(), int(b)) != m.bodies.end()) hand_over(m, int(b), nucleated, grown);
  }
}

// What the new surface took out of the material: the crack's growth in area (budget_area),
// filled with the mean conserved state of the body's failed vertices. It goes to the
// material's vertices inside the new surface within kHandOverReach vertices of them (or
// farther, see kHandOverShare), the same share per unit of their budget weight (the
// smoothed Heaviside over the solution elements, as budgets.cpp counts): the lost state
// mixed into theirs (a sum of admissible states stays admissible), every conserved
// component kept.
//
// Why the loop's area and not the change of the budgets' measure: the smoothed Heaviside
// sees a crack thinner than its width (2 x 1.5 h) as 0.45 h wide whatever its true opening
// (the deficit of the integral of H across a ridge of the level set), a bias that goes as
// the faces open. Handed over, it put 0.44 of a vertex's content per loop into the
// neighbours (+26 % density at spall-1d's first failure at 10 cells/mm, and the run
// blew up); the budgets show it as a transient of the thin crack instead.
void Cracks::hand_over(Material& m, int body, const std::vector<Candidate>& failed, double grown) {
  const Grid& g = grid_;
  const double eps = kHeavisideWidthCells * g.hmin();
  const int n0 = g.cells[0], n1 = g.cells[1], nc = m.physics->components();
  auto& V = m.solver->vertices();
  double mean[kMaxComponents] = {};
  int count = 0;
  for (const auto& c : failed) {
    if (c.body != body) continue;
    const std::size_t p = g.node(c.i, c.j);
    for (int k = 0; k < nc; ++k) mean[k] += V.U[k][p];
    ++count;
  }
  if (count == 0 || !(grown > 0.0)) return;
  double lost[kMaxComponents];
  for (int k = 0; k < nc; ++k) lost[k] = grown * mean[k] / count;
  // The recipients within `reach` of the failed vertices and their budget weight W.
  std::vector<char> near(std::size_t(n0 + 1) * std::size_t(n1 + 1), 0);
  double W = 0.0;
  for (int reach = kHandOverReach; reach <= kHandOverMaxReach; ++reach) {
    std::fill(near.begin(), near.end(), 0);
    for (const auto& c : failed) {
      if (c.body != body) continue;
      for (int jj = std::max(c.j - reach, 0); jj <= std::min(c.j + reach, n1); ++jj)
        for (int ii = std::max(c.i - reach, 0); ii <= std::min(c.i + reach, n0); ++ii)
          near[std::size_t(jj) * std::size_t(n0 + 1) + std::size_t(ii)] = 1;
    }
    W = 0.0;
    for (int j = 0; j <= n1; ++j)
      for (int i = 0; i <= n0; ++i)
        if (near[std::size_t(j) * std::size_t(n0 + 1) + std::size_t(i)] && m.phi[g.node(i, j)] < 0.0)
          W += se_moment(g, 0, i) * se_moment(g, 1, j) * heaviside(-m.phi[g.node(i, j)], eps);
    if (W * kHandOverShare >= grown) break;
  }
  if (!(W > 0.0)) {
    totals_.mass_unplaced += lost[0];
    totals_.energy_unplaced += lost[3];
    return;
  }
  for (int j = 0; j <= n1; ++j)
    for (int i = 0; i <= n0; ++i) {
      const std::size_t p = g.node(i, j);
      if (!near[std::size_t(j) * std::size_t(n0 + 1) + std::size_t(i)] || !(m.phi[p] < 0.0)) continue;
      for (int k = 0; k < nc; ++k) V.U[k][p] += lost[k] / W;
    }
  totals_.mass_handed += lost[0];
  totals_.energy_handed += lost[3];
}

std::vector<std::string> Cracks::log_columns() {
  return {"time", "cycle", "nucleated", "joined", "next_id", "mass_handed", "energy_handed", "mass_unplaced",
          "energy_unplaced"};
}

std::vector<double> Cracks::log_row(double t, double cycle) const {
  const CrackTotals& c = totals_;
  return {t, cycle, c.nucleated, c.joined, c.next_id, c.mass_handed, c.energy_handed, c.mass_unplaced,
          c.energy_unplaced};
}

CrackTotals Cracks::of_row(const std::vector<double>& r) {
  CrackTotals c;
  if (r.size() < 9) return c;
  c.nucleated = r[2], c.joined = r[3], c.next_id = r[4], c.mass_handed = r[5], c.energy_handed = r[6];
  c.mass_unplaced = r[7], c.energy_unplaced = r[8];
  return c;
}

}  // namespace crater::multimaterial
