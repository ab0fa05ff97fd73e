#include "postprocess/metrics/numpy_like.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

double interp(double x, const std::vector<double>& xp, const std::vector<double>& fp) {
  const std::size_t n = xp.size();
  if (x < xp[0]) return fp[0];
  if (x >= xp[n - 1]) return fp[n - 1];
  // j with xp[j] <= x < xp[j + 1]
  const std::size_t j = std::size_t(std::upper_bound(xp.begin(), xp.end(), x) - xp.begin()) - 1;
  if (xp[j] == x) return fp[j];
  const double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
  double r = slope * (x - xp[j]) + fp[j];
  if (std::isnan(r)) r = slope * (x - xp[j + 1]) + fp[j + 1];
  return r;
}

std::vector<double> gradient(const std::vector<double>& f, const std::vector<double>& x) {
  const std::size_t n = f.size();
  std::vector<double> out(n, 0.0), dx(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) dx[k] = x[k + 1] - x[k];
  bool uniform = true;
  for (std::size_t k = 1; k < dx.size(); ++k) uniform = uniform && dx[k] == dx[0];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (uniform) {
      out[k] = (f[k + 1] - f[k - 1]) / (2.0 * dx[0]);
    } else {
      const double d1 = dx[k - 1], d2 = dx[k];
      const double a = -d2 / (d1 * (d1 + d2)), b = (d2 - d1) / (d1 * d2), c = d1 / (d2 * (d1 + d2));
      out[k] = a * f[k - 1] + b * f[k] + c * f[k + 1];
    }
  }
  out[0] = (f[1] - f[0]) / dx[0];
  out[n - 1] = (f[n - 1] - f[n - 2]) / dx[n - 2];
  return out;
}

}  // namespace crater
