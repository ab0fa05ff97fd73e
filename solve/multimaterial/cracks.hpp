#pragma once
// Stage "cracks": crack growth by marker loops (the paper's section 3.3 and its figures 2
// and 10). After the fronts have moved, every vertex inside a body whose material has
// failed there (InterfacePhysics::failed: the damage or the porosity at its critical
// value) gets a small closed loop of markers around it, a crack front of the body
// (core/front.hpp); loops that come within the merge distance of each other are joined by
// marker surgery (solve/interfaces/crack_loops.hpp) into one crack, so that the crack grows
// as more points fail and stops where none do. The body's level set is its surfaces less
// its cracks (level_sets.hpp): the failed vertex becomes a traction-free void, a crack that
// reaches a surface opens the body, one that crosses it cuts it in two.
//
// The loop starts small (a radius of nucleation_radius_cells, 0.15 by default: the failed
// vertex outside, its neighbours a cell away inside) and opens with the motion of the two
// faces. What the new loops take out of the material (the crack's growth in area, filled
// with the failed vertices' state) is handed to the material's vertices within two cells
// inside the new surface, every conserved component alike (the lost states mixed into the
// recipients): the crack log (/series/multimaterial/cracks) holds per step what was handed
// over and what found no recipient.
#include <string>
#include <vector>

#include "core/front.hpp"
#include "core/scene.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

// One row of the crack log: cumulative since t = 0.
struct CrackTotals {
  double nucleated = 0;      // loops placed
  double joined = 0;         // merges of two loops into one
  double next_id = 0;        // the number the next crack gets (names <body>.crack<NNNNNN>)
  double mass_handed = 0;    // content the loops took out of the budgets and gave back (kg)
  double energy_handed = 0;  // (J)
  double mass_unplaced = 0;  // content with no recipient (lost from the budgets)
  double energy_unplaced = 0;
};

class Cracks {
 public:
  Cracks(const Scene& scene, const Grid& grid, const SideRules& sides);
  // One step's crack growth at time t (the end of the step): nucleation, merging, the
  // level sets projected again where a front changed, the content handed over. Fronts
  // stay sorted by name (the order a checkpoint reads them back in).
  void grow(std::vector<Front>& fronts, std::vector<Material>& mats, LevelSets& level_sets, double t);
  const CrackTotals& totals() const { return totals_; }
  void restore(const CrackTotals& t) { totals_ = t; }
  long cracks(const std::vector<Front>& fronts) const;

  // The crack log: columns and one row of the totals at (t, cycle).
  static std::vector<std::string> log_columns();
  std::vector<double> log_row(double t, double cycle) const;
  static CrackTotals of_row(const std::vector<double>& row);

 private:
  struct Candidate {
    int body, i, j;  // the body, the vertex
    int failed_neighbours;
  };
  bool shielded(const std::vector<Front>& loops, const std::vector<const Front*>& surfaces, double x, double y) const;
  bool shielded_by(const Front& front, double x, double y, double radius) const;
  std::vector<Candidate> failed_vertices(const std::vector<Material>& mats, const LevelSets& ls) const;
  void hand_over(Material& m, int body, const std::vector<Candidate>& failed, double grown);

  Grid grid_;
  SideRules sides_;
  std::vector<std::string> body_names_;
  std::vector<char> body_cracks_;  // per body: [[body]] cracks (its failed material grows cracks)
  double radius_, merge_distance_, spacing_, shield_;
  bool hand_over_;
  CrackTotals totals_;
};

}  // namespace crater::multimaterial
