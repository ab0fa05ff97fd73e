// The void growth model's functions (eqs. 13-17 = A17-A23); see void_growth.hpp.
#include "solve/materials/damage/void_growth.hpp"

#include <algorithm>
#include <cmath>

namespace crater::materials {
namespace {

constexpr int kNodes = 32;        // Gauss-Legendre nodes per panel
constexpr double kPanelT = 8.0;   // longest panel in t = -ln(1 - x)

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence).
void gauss_legendre(int N, std::vector<double>& x, std::vector<double>& w) {
  x.resize(std::size_t(N));
  w.resize(std::size_t(N));
  for (int i = 0; i < N; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (N + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= N; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = N * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    x[std::size_t(i)] = z;
    w[std::size_t(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace

VoidGrowth::VoidGrowth(const VoidGrowthParams& p) : p_(p) { gauss_legendre(kNodes, node_, weight_); }

// P = -int_{x2}^{x1} x^(n-1) (1 - x)^(-2n/3) dx with x = -c (void_growth.hpp). The integrand
// is singular at both ends of (0, 1), and [x2, x1] comes close to 0 (xi near xi0) and to 1
// (xi >> xi0: 1 - x1 = xi0 (1 - xi) / (xi (1 - xi0))). Split at 1/2 and remove each end's
// singularity by a change of variable, which leaves smooth integrands for Gauss-Legendre:
//   below 1/2, u = x^n:          (1/n) int (1 - u^(1/n))^(-2n/3) du,
//   above 1/2, t = -ln(1 - x):   int x^(n-1) e^(-(1 - 2n/3) t) dt, in panels of kPanelT.
// 32 nodes per panel: 6.7e-10 relative to the incomplete beta function at worst (24 gave
// 2.7e-9, 64 1.9e-11; the u^(1/n) branch at u = 0 limits the lower part); one P costs
// 64-96 pow/exp, which is most of the model's cost where points are in tension.
double VoidGrowth::P(double xi) const {
  const double xi0 = p_.xi0, n = p_.n;
  if (!(xi > xi0)) return 0.0;
  const double x2 = (xi - xi0) / (1.0 - xi0);         // -c2
  const double x1 = (xi - xi0) / (xi * (1.0 - xi0));  // -c1
  const double b = 1.0 - 2.0 * n / 3.0;
  double sum = 0.0;
  auto gl = [&](double a0, double a1, auto&& f) {
    const double mid = 0.5 * (a0 + a1), half = 0.5 * (a1 - a0);
    double s = 0.0;
    for (int k = 0; k < kNodes; ++k) s += weight_[std::size_t(k)] * f(mid + half * node_[std::size_t(k)]);
    return half * s;
  };
  if (x2 < 0.5) {
    const double u0 = std::pow(x2, n), u1 = std::pow(std::min(x1, 0.5), n);
    sum += gl(u0, u1, [&](double u) { return std::pow(1.0 - std::pow(u, 1.0 / n), -2.0 * n / 3.0); }) / n;
  }
  if (x1 > 0.5) {
    const double t0 = -std::log1p(-std::max(x2, 0.5)), t1 = -std::log1p(-x1);
    const int panels = std::max(1, int(std::ceil((t1 - t0) / kPanelT)));
    const double dt = (t1 - t0) / panels;
    for (int j = 0; j < panels; ++j)
      sum += gl(t0 + j * dt, t0 + (j + 1) * dt, [&](double t) {
        const double x = -std::expm1(-t);
        return std::pow(x, n - 1.0) * std::exp(-b * t);
      });
  }
  return -sum;
}

double VoidGrowth::G(double xi) const {
  const double xi0 = p_.xi0;
  return std::cbrt((1.0 - xi) / (1.0 - xi0)) * (1.0 - std::cbrt(xi0 / xi));
}

double VoidGrowth::F(double xi) const {
  const double xi0 = p_.xi0;
  return std::pow((1.0 - xi0) / (1.0 - xi), 2.0 / 3.0) *
         (std::pow(xi / xi0, 2.0 / 3.0) / xi - 1.0);
}

double VoidGrowth::threshold(double xi) const {
  const double k = 4.0 * std::sqrt(3.0) / 9.0;
  return k * (1.0 - xi) * (p_.A * std::log(1.0 / xi) - p_.B * std::pow(2.0 / 3.0, p_.n) * P(xi)) -
         (4.0 / 3.0) * p_.h * (1.0 - xi) * G(xi);
}

double VoidGrowth::rate(double xi, double sigma) const {
  xi = std::max(xi, p_.xi0);
  if (xi >= p_.critical) return 0.0;
  // The B term only raises sigma_g (P <= 0): a stress below the rest of it grows nothing,
  // which skips the quadrature wherever the point is not in strong tension.
  const double k = 4.0 * std::sqrt(3.0) / 9.0;
  const double lower = k * (1.0 - xi) * p_.A * std::log(1.0 / xi) -
                       (4.0 / 3.0) * p_.h * (1.0 - xi) * G(xi);
  if (!(sigma > lower)) return 0.0;
  const double over = sigma - threshold(xi);
  if (!(over > 0.0)) return 0.0;
  return 27.0 / (8.0 * std::sqrt(3.0)) * over * std::exp(p_.phi * xi) / (p_.eta * F(xi));
}

}  // namespace crater::materials
