#pragma once
// The few array operations the strip metrics use, in numpy's own arithmetic (interp,
// gradient over unevenly spaced times), so that the figures match the earlier scripts'.
#include <vector>

namespace crater {

// Linear interpolation of (xp, fp) at x; xp ascending; clamped to the end values.
double interp(double x, const std::vector<double>& xp, const std::vector<double>& fp);
// d f / d x at every x: second-order central differences inside, one-sided at the ends.
std::vector<double> gradient(const std::vector<double>& f, const std::vector<double>& x);

}  // namespace crater
