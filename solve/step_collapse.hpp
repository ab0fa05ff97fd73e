#pragma once
// The time loop's guard against a runaway signal speed: a stable step below kFraction of
// the largest the run segment has taken stops the run (solve/driver.cpp says why).
#include <algorithm>
#include <cmath>

namespace crater {

class StepCollapse {
 public:
  // The 6 km/s aluminium sphere's jet at 0.067 mm with the paper's Mie-Gruneisen expansion
  // took the step from 2.6e-9 to 3.4e-12 s (1.3e-3) and back; a contact that compresses
  // shrinks it a few times.
  static constexpr double kFraction = 1e-4;
  // True if dt has collapsed; otherwise records it.
  bool collapsed(double dt) {
    if (std::isfinite(dt)) largest_ = std::max(largest_, dt);
    return dt < kFraction * largest_;
  }
  double largest() const { return largest_; }

 private:
  double largest_ = 0.0;
};

}  // namespace crater
