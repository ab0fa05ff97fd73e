#pragma once
// Kinematic mode: a prescribed velocity field moves the marker fronts; the level sets are
// projected from them. No hydrodynamics.
#include <memory>

#include "core/run_state.hpp"
#include "solve/stepper.hpp"
#include "solve/interfaces/front_tracker.hpp"
#include "solve/kinematics/velocity_field.hpp"

namespace crater {

class KinematicStepper : public Stepper {
 public:
  explicit KinematicStepper(const Scene& scene);
  // The largest stable step at time t (CFL of the scene times h / |u|max).
  double stable_dt(double t) const override;
  // Advances the fronts from t to t + dt.
  void advance(RunState& s, double t, double dt) override;
  // Projects level sets and samples the node velocity at time t (before an output).
  void fill_fields(RunState& s, double t) const override;
  // Times at which the field changes abruptly; steps end on them.
  double next_event_after(double t) const override;
  // Marker count and enclosed area.
  std::string norm(const RunState& s) const override;
  // The front tracking options.
  std::string describe() const override;

 private:
  const Scene& scene_;
  std::unique_ptr<VelocityField> field_;
  std::unique_ptr<FrontTracker> tracker_;
  mutable double separable_dt_ = -1;  // cached bound of a separable field
};

VelocityFieldSpec velocity_spec(const Scene& scene);
FrontTrackingOptions tracking_options(const Scene& scene);

}  // namespace crater
