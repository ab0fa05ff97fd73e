#include "solve/kinematic_step.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "core/levelset.hpp"

namespace crater {

VelocityFieldSpec velocity_spec(const Scene& scene) {
  const KinematicsSpec& k = *scene.kinematics;
  VelocityFieldSpec v;
  v.type = k.field;
  v.velocity = k.velocity;
  v.center = k.center;
  v.omega = k.omega;
  v.period = k.period;
  v.reverse_at = k.reverse_at;
  v.lower = scene.grid.lower;
  v.upper = scene.grid.upper;
  return v;
}

FrontTrackingOptions tracking_options(const Scene& scene) {
  FrontTrackingOptions o;
  o.interpolation = scene.fronts.interpolation;
  o.merge_below = scene.fronts.merge_below;
  o.insert_above = scene.fronts.insert_above;
  o.insertion = scene.fronts.insertion;
  o.projection = scene.fronts.projection;
  o.spacing = scene.fronts.spacing;
  return o;
}

KinematicStepper::KinematicStepper(const Scene& scene) : scene_(scene) {
  if (!scene.kinematics) throw InputError(scene.path + ": kinematics: missing [kinematics] section");
  field_ = make_velocity_field(velocity_spec(scene));
  tracker_ = std::make_unique<FrontTracker>(scene.grid, tracking_options(scene));
}

double KinematicStepper::stable_dt(double t) const {
  // The tracker's bound is 0.5 h/|u|max (the paper's); the scene's CFL scales it. A
  // separable field's bound is its peak over time: sample the grid once, not every step.
  if (field_->separable()) {
    if (separable_dt_ < 0) separable_dt_ = tracker_->stable_dt(*field_, t);
    return separable_dt_ * (scene_.solver.cfl / 0.5);
  }
  return tracker_->stable_dt(*field_, t) * (scene_.solver.cfl / 0.5);
}

void KinematicStepper::advance(RunState& s, double t, double dt) {
  tracker_->advance(s.fronts, *field_, t, dt);
  const Grid& g = s.grid();
  for (const auto& f : s.fronts)
    for (std::size_t k = 0; k < f.size(); ++k)
      if (!std::isfinite(f.x[k]) || !std::isfinite(f.y[k]) || !g.contains(f.x[k], f.y[k]))
        throw RunError("front '" + f.name + "' marker " + std::to_string(k) + " at (" +
                       std::to_string(f.x[k]) + ", " + std::to_string(f.y[k]) +
                       ") m left the grid or became non-finite at t = " + std::to_string(t + dt) + " s");
}

void KinematicStepper::fill_fields(RunState& s, double t) const {
  const Grid& g = s.grid();
  for (std::size_t b = 0; b < s.scene.bodies.size(); ++b) {
    const std::string& body = s.scene.bodies[b].name;
    for (const auto& f : s.fronts)
      if (f.body == body) tracker_->project(f, s.levelsets[b]);
  }
  for (int j = -g.ghost; j <= g.cells[1] + g.ghost; ++j)
    for (int i = -g.ghost; i <= g.cells[0] + g.ghost; ++i) {
      auto u = field_->at(g.xn(i), g.yn(j), t);
      s.velocity->u[g.node(i, j)] = u[0];
      s.velocity->v[g.node(i, j)] = u[1];
    }
}

double KinematicStepper::next_event_after(double t) const {
  const double r = scene_.kinematics->reverse_at;
  return r > t ? r : std::numeric_limits<double>::infinity();
}

}  // namespace crater

namespace crater {

std::string KinematicStepper::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  fronts: interpolation %s, insertion %s, merge below %.3g d, insert above %.3g d, projection %s\n",
                scene_.fronts.interpolation.c_str(), scene_.fronts.insertion.c_str(), scene_.fronts.merge_below,
                scene_.fronts.insert_above, scene_.fronts.projection.c_str());
  return buf;
}

std::string KinematicStepper::norm(const RunState& s) const {
  double area = 0;
  std::size_t markers = 0;
  for (const auto& f : s.fronts) {
    area += polygon_area(f);
    markers += f.size();
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "markers %zu  area %.10e", markers, area);
  return buf;
}

}  // namespace crater
