#include "solve/materials/radial_return.hpp"

#include <cmath>

#include "core/roots.hpp"

namespace crater::materials {

namespace {

ReturnResult return_by(bool own, double sigma_trial, double G, const Strength& model,
                       const YieldState& state, double dt) {
  ReturnResult r;
  const double y_static = model.yield(state);  // rate 0 as given: the lowest yield stress
  if (!(sigma_trial > y_static)) {
    r.yield = y_static;
    return r;
  }
  r.plastic = true;
  double y0, h;
  double d;
  if (model.linear(state, y0, h)) {
    d = (sigma_trial - y0) / (3.0 * G + h);
  } else if (!(own && model.plastic_increment(sigma_trial, G, state, dt, y_static, d, r.iterations))) {
    auto f = [&](double x) {
      YieldState s = state;
      s.eps_p += x;
      s.rate = dt > 0.0 ? x / dt : 0.0;
      return sigma_trial - 3.0 * G * x - model.yield(s);
    };
    // f(0) = sigma_trial - y_static > 0 > f(sigma_trial / 3G) = -sigma_y: Illinois regula
    // falsi in the bracket.
    const double b = sigma_trial / (3.0 * G);
    d = illinois_root(f, 0.0, b, sigma_trial - y_static, f(b), 1e-13 * sigma_trial / (3.0 * G), 1e-14 * sigma_trial, 200,
                      &r.iterations);
  }
  if (d > sigma_trial / (3.0 * G)) d = sigma_trial / (3.0 * G);
  r.dep = d;
  const double s_new = sigma_trial - 3.0 * G * d;
  r.scale = s_new / sigma_trial;
  r.yield = s_new;
  return r;
}

}  // namespace

ReturnResult radial_return(double sigma_trial, double G, const Strength& model,
                           const YieldState& state, double dt) {
  return return_by(true, sigma_trial, G, model, state, dt);
}

ReturnResult radial_return_bracketed(double sigma_trial, double G, const Strength& model,
                                     const YieldState& state, double dt) {
  return return_by(false, sigma_trial, G, model, state, dt);
}

void return_point(const Strength& model, const ReturnBlock& b, int k, double G, double dt) {
  YieldState st;
  st.eps_p = b.eps_p[k], st.T = b.T[k], st.D = b.D[k], st.p = b.p[k];
  const ReturnResult r = radial_return(b.sigma_trial[k], G, model, st, dt);
  b.plastic[k] = r.plastic, b.dep[k] = r.dep, b.scale[k] = r.scale, b.yield[k] = r.yield;
}

void Strength::return_block(const ReturnBlock& b, double G, double dt) const {
  for (int k = 0; k < b.n; ++k) return_point(*this, b, k, G, dt);
}

}  // namespace crater::materials
