#pragma once
// What the time loop asks of a scene's mode: a stable step, one step, the fields of an
// output, the instants a step must land on, and a checksum-like norm for the progress
// line. One implementation per mode (solve/modes.hpp lists them).
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/run_state.hpp"

namespace crater {

class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual double stable_dt(double t) const = 0;
  virtual void advance(RunState& s, double t, double dt) = 0;
  // Brings derived fields up to date before a checkpoint is written.
  virtual void fill_fields(RunState& s, double t) const = 0;
  virtual double next_event_after(double /*t*/) const { return std::numeric_limits<double>::infinity(); }
  // A few numbers that change if anything changes ("mass 1.234e+00 energy ...").
  virtual std::string norm(const RunState& s) const = 0;
  // Where the fastest signal of the present state is and what it is ("a signal speed of
  // 1.2e+06 m/s in material 'alu' at vertex ..."), for the message of a collapsed step.
  virtual std::string fastest_signal() const { return "a signal speed ran away"; }
  // The folder the run's checkpoints go to (for diagnostics files written beside them).
  virtual void set_output_folder(const std::string& /*folder*/) {}
  // The mode's effective options, lines of the run's opening echo ("" where none beyond
  // the scene's [solver]).
  virtual std::string describe() const { return ""; }
  // Where a step spends its time, one line per stage ("" where the mode has no stages).
  virtual std::string stage_report() const { return ""; }
  // Seconds spent since the stepper was made in groups of stages that a run's log keeps
  // (solve_log.jsonl: each a key of its own), e.g. interface tracking and crack handling.
  virtual std::vector<std::pair<std::string, double>> cost_groups() const { return {}; }
};

}  // namespace crater
