#include "solve/scheme_setup.hpp"

namespace crater {

cese::Options scheme_options(const SchemeSpec& s) {
  cese::Options o;
  o.derivative = s.derivative == "c_tau" ? cese::Derivative::c_tau : cese::Derivative::a_alpha;
  o.alpha = s.alpha;
  o.sigma0 = s.sigma0;
  o.implicit_source = s.implicit_source;
  o.geometric_sources = s.geometric_sources;
  o.positivity_fallback = s.positivity_fallback;
  o.axisymmetric_form = s.axisymmetric_form == "r_weighted"          ? cese::AxisymmetricForm::r_weighted
                        : s.axisymmetric_form == "geometric_sources" ? cese::AxisymmetricForm::geometric_sources
                                                                     : cese::AxisymmetricForm::automatic;
  return o;
}

cese::Boundaries scheme_boundaries(const Scene& scene) {
  cese::Boundaries bc;
  for (int k = 0; k < 4; ++k) {
    const std::string& b = scene.boundary[k];
    bc[k].kind = b == "axis"       ? cese::Boundary::axis
                 : b == "wall"     ? cese::Boundary::slip_wall
                 : b == "clamped"  ? cese::Boundary::clamped_wall
                 : b == "inflow"   ? cese::Boundary::inflow
                 : b == "periodic" ? cese::Boundary::periodic
                                   : cese::Boundary::outflow;
    if (bc[k].kind == cese::Boundary::inflow) {
      const FlowState& f = *scene.inflow;
      bc[k].inflow_primitive = {f.density, f.velocity[0], f.velocity[1], f.pressure};
    }
  }
  return bc;
}

}  // namespace crater
