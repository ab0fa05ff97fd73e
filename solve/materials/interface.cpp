#include "solve/materials/interface.hpp"

#include <cmath>

#include "core/roots.hpp"
#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

namespace {

// Normal/tangential parts of an in-plane deviator, n = (nx, ny), t = (-ny, nx).
void rotate_in(double nx, double ny, double sxx, double syy, double sxy, double& snn, double& stt,
               double& snt) {
  snn = nx * nx * sxx + 2 * nx * ny * sxy + ny * ny * syy;
  stt = ny * ny * sxx - 2 * nx * ny * sxy + nx * nx * syy;
  snt = nx * ny * (syy - sxx) + (nx * nx - ny * ny) * sxy;
}
void rotate_out(double nx, double ny, double snn, double stt, double snt, double& sxx, double& syy,
                double& sxy) {
  sxx = nx * nx * snn + ny * ny * stt - 2 * nx * ny * snt;
  syy = ny * ny * snn + nx * nx * stt + 2 * nx * ny * snt;
  sxy = nx * ny * (snn - stt) + (nx * nx - ny * ny) * snt;
}

class RegistryInterface final : public InterfacePhysics {
 public:
  RegistryInterface(const MaterialModels& m, std::shared_ptr<const Physics> physics)
      : physics_(std::move(physics)), L_(m.layout), G_(m.constants.G), rho0_(m.density),
        reference_T_(m.constants.reference_T), yield_(m.yield), damage_(m.damage_model), voids_(m.void_model),
        nw_(int(physics_->primitive_names().size())) {}

  const Physics& physics() const override { return *physics_; }
  int primitives() const override { return nw_; }

  FaceState face(const double* w, double nx, double ny) const override {
    FaceState f;
    const double rho = w[0], u = w[1], v = w[2], p = w[3];
    f.u = u * nx + v * ny;
    f.ut = -u * ny + v * nx;
    double snn = 0, stt = 0, snt = 0;
    const double a = matrix_fraction(w);
    if (L_.sxx >= 0) rotate_in(nx, ny, a * w[L_.sxx], a * w[L_.syy], a * w[L_.sxy], snn, stt, snt);
    f.sigma = -p + snn;
    f.tau = snt;
    // c_L from the physics' signal speed at rest.
    double U[kMaxComponents], ws[kMaxComponents];
    for (int c = 0; c < nw_; ++c) ws[c] = w[c];
    ws[1] = ws[2] = 0.0;
    physics_->to_conserved(ws, U);
    f.Z = rho * rest_signal_speed(U);
    f.Zs = L_.sxx >= 0 ? std::sqrt(rho * shear_modulus(w)) : 0.0;
    return f;
  }

  void with_traction(const double* wa, double nx, double ny, double un, double ut, double sigma, double tau,
                     double* wg) const override {
    for (int c = 0; c < nw_; ++c) wg[c] = wa[c];
    wg[1] = un * nx - ut * ny;
    wg[2] = un * ny + ut * nx;
    double snn = 0, stt = 0, snt = 0;
    if (L_.sxx >= 0) {
      const double a = matrix_fraction(wa);  // the ghost keeps xi
      rotate_in(nx, ny, a * wa[L_.sxx], a * wa[L_.syy], a * wa[L_.sxy], snn, stt, snt);
      rotate_out(nx, ny, snn, stt, tau, wg[L_.sxx], wg[L_.syy], wg[L_.sxy]);
      if (L_.xi >= 0) wg[L_.sxx] /= a, wg[L_.syy] /= a, wg[L_.sxy] /= a;
    }
    const double p_g = snn - sigma;
    wg[0] = hugoniot_density(wa, snn, p_g);
    wg[3] = p_g;
  }

  WaveEnd wave(const double* w, double nx, double ny, double sigma) const override;

  void with_wave(const double* wa, double nx, double ny, double un, double ut, double sigma, double tau,
                 const WaveEnd& end, double* wg) const override {
    for (int c = 0; c < nw_; ++c) wg[c] = wa[c];
    wg[1] = un * nx - ut * ny;
    wg[2] = un * ny + ut * nx;
    wg[0] = end.rho;
    wg[3] = end.snn - sigma;  // = end.p up to the root's tolerance
    if (L_.sxx >= 0) {
      double snn = 0, stt = 0, snt = 0;
      const double a = matrix_fraction(wa);
      rotate_in(nx, ny, a * wa[L_.sxx], a * wa[L_.syy], a * wa[L_.sxy], snn, stt, snt);
      rotate_out(nx, ny, end.snn, stt - 0.5 * (end.snn - snn), tau, wg[L_.sxx], wg[L_.syy], wg[L_.sxy]);
      if (L_.xi >= 0) wg[L_.sxx] /= a, wg[L_.syy] /= a, wg[L_.sxy] /= a;
    }
  }

  void reflected(const double* wi, double nx, double ny, double* wg) const override {
    for (int c = 0; c < nw_; ++c) wg[c] = wi[c];
    double snn = 0, stt = 0, snt = 0;
    if (L_.sxx >= 0) {
      const double a = matrix_fraction(wi);
      rotate_in(nx, ny, a * wi[L_.sxx], a * wi[L_.syy], a * wi[L_.sxy], snn, stt, snt);
      rotate_out(nx, ny, snn, stt, -snt, wg[L_.sxx], wg[L_.syy], wg[L_.sxy]);
      if (L_.xi >= 0) wg[L_.sxx] /= a, wg[L_.syy] /= a, wg[L_.sxy] /= a;
    }
    const double p_g = 2.0 * snn - wi[3];  // sigma_nn(ghost) = -sigma_nn(image)
    wg[0] = hugoniot_density(wi, snn, p_g);
    wg[3] = p_g;
  }

  void body_state(double u, double v, double T, double* w) const override {
    for (int c = 0; c < nw_; ++c) w[c] = 0.0;
    w[0] = rho0_;
    w[1] = u;
    w[2] = v;
    if (L_.T >= 0) w[L_.T] = T;
    if (L_.xi >= 0 && voids_) {
      // The material's density is the matrix's: a body at rest holds the initial porosity
      // xi0 in a matrix at its reference density, so its density is (1 - xi0) rho0.
      w[L_.xi] = voids_->initial();
      w[0] = (1.0 - voids_->initial()) * rho0_;
    }
  }

  double shear_modulus(const double*) const override { return L_.sxx >= 0 ? G_ : 0.0; }

  double elastic_energy(const double* U) const override {
    if (L_.sxx < 0 || !(G_ > 0)) return 0.0;
    const double sxx = U[L_.sxx], syy = U[L_.syy], sxy = U[L_.sxy], stt = -(sxx + syy);
    return (sxx * sxx + syy * syy + stt * stt + 2 * sxy * sxy) / (4 * G_);
  }

  // D at its critical value, or xi at the critical porosity.
  bool failed(const double* w) const override {
    return (damage_ && L_.D >= 0 && w[L_.D] >= damage_->critical()) ||
           (voids_ && L_.xi >= 0 && w[L_.xi] >= voids_->critical());
  }

 private:
  // Density at pressure p_g on the Rankine-Hugoniot curve through the state wa (normal
  // stress P = p - s_nn, compression positive; the deviator is kept, so P_g - P_a =
  // p_g - p_a):  e_g = e_a + (P_a + P_g)(1/rho_a - 1/rho_g)/2  and p(rho_g, e_g) = p_g,
  // solved for rho_g. For expansions it is the Hugoniot branch below the state,
  // second-order close to the isentrope. A linearised density (rho_a + dp/c_b^2) instead
  // leaves the ghost at the wrong entropy: in the impact-1d case it heated the interface
  // layer instead of compressing it, and the plateau collapsed.
  double hugoniot_density(const double* wa, double snn, double p_g) const {
    const double rho_a = wa[0], p_a = wa[3];
    if (p_g == p_a) return rho_a;
    const int nc = physics_->components();
    double Ua[kMaxComponents], U[kMaxComponents], w[kMaxComponents];
    for (int c = 0; c < nw_; ++c) w[c] = wa[c];
    w[1] = w[2] = 0.0;
    physics_->to_conserved(w, Ua);
    const double e_a = Ua[3] / rho_a;
    const double mean_P = 0.5 * (p_a + p_g) - snn;
    auto g = [&](double rho) {
      for (int c = 0; c < nc; ++c) U[c] = Ua[c];
      U[0] = rho, U[1] = U[2] = 0.0;
      U[3] = rho * (e_a + mean_P * (1.0 / rho_a - 1.0 / rho));
      physics_->to_primitive(U, w);
      return w[3] - p_g;
    };
    // Compression (p_g > p_a) lies at rho > rho_a, expansion below; g rises with rho:
    // bracket, then regula falsi (a few evaluations where bisection took 48).
    const double lo = p_g > p_a ? rho_a : 0.6 * rho_a, hi = p_g > p_a ? 1.6 * rho_a : rho_a;
    const double glo = g(lo), ghi = g(hi);
    if (!(glo <= 0.0 && ghi >= 0.0)) return p_g > p_a ? hi : lo;  // beyond the bracket: clamp
    return illinois_root(g, lo, hi, glo, ghi, 1e-12 * rho_a, 1e-13 * std::fabs(p_g - p_a), 60);
  }

  // Pressure, and the squares of the bulk and longitudinal sound speeds, at (rho, e) with
  // the rest of the state w (deviator, scalars) kept; without `speeds` only the pressure
  // (the Hugoniot root and the elastic-limit state need no more).
  struct Bulk {
    double p, cb2 = 0, cl2 = 0;
  };
  Bulk bulk_at(const double* w, double rho, double e, bool speeds = true) const;
  // The physics' signal speed of a conserved state at rest (c_L for a solid).
  double rest_signal_speed(const double* U) const {
    const double* Up[kMaxComponents];
    for (int c = 0; c < physics_->components(); ++c) Up[c] = &U[c];
    double x = 1.0, s = 0.0;
    PointRow row{1, Up, Up, Up, &x, 0.0};
    physics_->signal_speeds(row, nullptr, nullptr, &s);
    return s;
  }
  double yield_stress(const double* w) const;
  // The bulk path from (rho, e, p) to pressure p_t with the normal deviator snn held:
  // Hugoniot (compression) or release isentrope (expansion); du is the plastic wave's
  // velocity change (negative in compression).
  WaveEnd bulk_wave(const double* w, double rho, double e, double p, double snn, double p_t) const;

  std::shared_ptr<const Physics> physics_;
  Layout L_;
  double G_, rho0_, reference_T_;
  std::shared_ptr<const Strength> yield_;
  // 1 - xi, the share of the element's stress the matrix deviator carries (1 without
  // porosity): sigma = (1 - xi) sigma_s (void_growth.hpp).
  double matrix_fraction(const double* w) const { return L_.xi >= 0 ? 1.0 - w[L_.xi] : 1.0; }

  std::shared_ptr<const Damage> damage_;
  std::shared_ptr<const VoidGrowth> voids_;
  int nw_;
};

RegistryInterface::Bulk RegistryInterface::bulk_at(const double* w, double rho, double e, bool speeds) const {
  double wr[kMaxComponents], U[kMaxComponents], wp[kMaxComponents];
  for (int c = 0; c < nw_; ++c) wr[c] = w[c];
  wr[0] = rho, wr[1] = wr[2] = 0.0, wr[3] = 0.0;
  physics_->to_conserved(wr, U);
  U[3] = rho * e;
  physics_->to_primitive(U, wp);
  Bulk b;
  b.p = wp[3];
  if (!speeds) return b;
  // c_L from the physics' signal speed at rest (as face()), c_b from it without the shear part.
  const double sp = rest_signal_speed(U);
  b.cl2 = sp * sp;
  b.cb2 = b.cl2 - (L_.sxx >= 0 ? 4.0 * shear_modulus(w) / (3.0 * rho) : 0.0);
  return b;
}

double RegistryInterface::yield_stress(const double* w) const {
  if (!yield_ || L_.sxx < 0) return 0.0;
  YieldState st;
  st.eps_p = L_.ep >= 0 ? w[L_.ep] : 0.0;
  st.T = L_.T >= 0 ? w[L_.T] : reference_T_;
  st.D = L_.D >= 0 ? w[L_.D] : 0.0;
  return yield_->yield(st) * matrix_fraction(w);
}

WaveEnd RegistryInterface::bulk_wave(const double* w, double rho, double e, double p, double snn,
                                     double p_t) const {
  WaveEnd r;
  r.rho = rho, r.p = p, r.snn = snn;
  if (p_t == p) return r;
  const double P = p - snn, P_t = p_t - snn;  // normal stress, compression positive
  if (p_t > p) {
    // Shock: Rankine-Hugoniot with the normal stress, e_t = e + (P + P_t)(1/rho - 1/rho_t)/2,
    // p(rho_t, e_t) = p_t; du = -sqrt((P_t - P)(1/rho - 1/rho_t)).
    auto g = [&](double rt) { return bulk_at(w, rt, e + 0.5 * (P + P_t) * (1.0 / rho - 1.0 / rt), false).p - p_t; };
    double lo = rho, hi = 1.3 * rho, glo = g(lo), ghi = g(hi);
    for (int k = 0; k < 40 && ghi < 0.0; ++k) lo = hi, glo = ghi, hi *= 1.3, ghi = g(hi);
    if (!(ghi >= 0.0) || !(glo <= 0.0)) {
      r.ok = false;
      return r;
    }
    const double rt = illinois_root(g, lo, hi, glo, ghi, 1e-12 * rho, 1e-10 * std::fabs(p_t - p), 80);
    r.rho = rt, r.p = p_t;
    r.du = -std::sqrt(std::fmax((P_t - P) * (1.0 / rho - 1.0 / rt), 0.0));
    return r;
  }
  // Release: along the isentrope of the normal stress, drho = dp / c_b^2, de = P drho / rho^2,
  // du = int dp / (rho c_b), midpoint rule in p. Second order: on the release of Al 1100
  // from 76 GPa to zero the error in du against a fine RK4 integration is 1.6e-3 at 16
  // steps, 4.3e-4 at 32, below 2e-4 at 64 (solids.InterfaceWaves.Release*); 16 keep it two
  // orders below the acoustic problem's error there (30 %) at a quarter of 64's cost.
  const int steps = 16;
  const double dp = (p_t - p) / steps;
  double rr = rho, ee = e, pp = p, du = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Bulk b0 = bulk_at(w, rr, ee);
    if (!(b0.cb2 > 0.0)) {
      r.ok = false;
      break;
    }
    const double drho_h = 0.5 * dp / b0.cb2;
    const double rm = rr + drho_h, em = ee + (pp - snn) * drho_h / (rr * rr);
    const Bulk bm = bulk_at(w, rm, em);
    if (!(bm.cb2 > 0.0) || !(rm > 0.0)) {
      r.ok = false;
      break;
    }
    const double Pm = pp + 0.5 * dp - snn;
    const double drho = dp / bm.cb2;
    du -= dp / (rm * std::sqrt(bm.cb2));
    ee += Pm * drho / (rm * rm);
    rr += drho;
    pp += dp;
  }
  (void)P, (void)P_t;
  r.rho = rr, r.p = pp, r.du = du;
  return r;
}

WaveEnd RegistryInterface::wave(const double* w, double nx, double ny, double sigma) const {
  const double rho = w[0], p = w[3];
  double snn = 0, stt = 0, snt = 0;
  const double a = matrix_fraction(w);
  if (L_.sxx >= 0) rotate_in(nx, ny, a * w[L_.sxx], a * w[L_.syy], a * w[L_.sxy], snn, stt, snt);
  const double sig_a = -p + snn;
  WaveEnd r;
  r.rho = rho, r.p = p, r.snn = snn;
  if (sigma == sig_a) return r;
  double wr[kMaxComponents], U[kMaxComponents];
  for (int c = 0; c < nw_; ++c) wr[c] = w[c];
  wr[1] = wr[2] = 0.0;
  physics_->to_conserved(wr, U);
  const double e = U[3] / rho;
  const Bulk b = bulk_at(w, rho, e);
  const double G = L_.sxx >= 0 ? shear_modulus(w) : 0.0;
  const double Y = yield_stress(w);
  const bool compress = sigma < sig_a;
  // Elastic precursor: the normal deviator runs from snn to its uniaxial-strain yield
  // value -+2Y/3; traction and deviator change as rho c_L^2 and 4G/3 per unit strain.
  double room = 0.0;
  if (G > 0.0 && Y > 0.0) room = std::fmax(compress ? snn + 2.0 * Y / 3.0 : 2.0 * Y / 3.0 - snn, 0.0);
  const double M = rho * b.cl2;                      // longitudinal modulus
  const double dP_el = G > 0.0 ? room * M / (4.0 * G / 3.0) : 0.0;  // traction range
  const double dP = sig_a - sigma;                   // rise of the normal compression
  const double Z = rho * std::sqrt(b.cl2);
  if (std::fabs(dP) <= dP_el) {
    const double eps = dP / M;  // volumetric strain (compression positive)
    r.du = -dP / Z;
    r.rho = rho / (1.0 - eps);
    r.p = p + rho * b.cb2 * eps;
    r.snn = snn - (4.0 * G / 3.0) * eps;
    return r;
  }
  // Elastic part to the limit, then the plastic wave with the deviator at yield.
  const double dPe = compress ? dP_el : -dP_el;
  const double eps = dPe / M;
  const double rho_e = rho / (1.0 - eps);
  const double P_a = p - snn;
  const double e_e = e + (P_a + 0.5 * dPe) * (1.0 / rho - 1.0 / rho_e);
  const double snn_e = snn - (4.0 * G / 3.0) * eps;
  const double p_e = bulk_at(w, rho_e, e_e, false).p;
  const double p_t = (-sigma) + snn_e;  // bulk pressure behind: P_t = -sigma = p_t - snn_e
  WaveEnd pl = bulk_wave(w, rho_e, e_e, p_e, snn_e, p_t);
  pl.du += -dPe / Z;
  return pl;
}

}  // namespace

std::unique_ptr<const InterfacePhysics> make_interface_physics(const MaterialModels& models,
                                                                std::shared_ptr<const Physics> physics) {
  return std::make_unique<RegistryInterface>(models, std::move(physics));
}

}  // namespace crater::materials
