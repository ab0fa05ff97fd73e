#pragma once
// The crack outputs of a run's checkpoints, gathered in time order (crater-post's finest
// level): per checkpoint a _cracks.vtp in the ParaView series (part 2 of the .pvd), and
// two tables in the output folder:
//   cracks.csv         time_s, crack, body, k, x_m, y_m: every marker of every crack
//   crack_summary.csv  time_s, crack, body, markers, length_m, opening_m, area_m2,
//                      nucleation_time_s: every crack (postprocess/metrics/cracks.hpp)
//   fragments.csv      time_s, body, piece, cells, mass_kg, centre_x_m, centre_y_m, u_m_s,
//                      v_m_s, kinetic_energy_J, lower_m, upper_m: every piece of every body
//                      (postprocess/metrics/fragments.hpp), its number the rank by mass
//                      within its body at that time
// A run without cracks gets no .vtp. Once a crack appears, every checkpoint of the series
// has one, empty where it holds no crack (those before it are written then), so that each
// time of the .pvd has the same parts.
#include <sstream>
#include <string>
#include <vector>

#include "core/run_state.hpp"
#include "postprocess/vtk_export.hpp"

namespace crater {

class CrackSeries {
 public:
  // pv_dir: the ParaView folder ("" for no .vtp files); name: the case name.
  CrackSeries(std::string pv_dir, std::string name);
  // Adds checkpoint s (stem: its file name without .h5) and its .vtp's entry to pvd.
  void add(const RunState& s, const std::string& stem, std::vector<PvdEntry>& pvd);
  // cracks.csv and crack_summary.csv into folder out.
  void write_tables(const std::string& out) const;

 private:
  std::string pv_dir_, name_;
  bool any_ = false;
  std::vector<std::pair<double, std::string>> earlier_;  // checkpoints before the first crack: time, stem
  std::ostringstream markers_, summary_, fragments_;
};

}  // namespace crater
