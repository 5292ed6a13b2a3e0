#include "report/shear_curve.h"

#include <algorithm>
#include <cmath>

namespace shearbox::report {

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || !(at >= x.front() && at <= x.back())) return NAN;
  const auto upper = std::lower_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  if (i == 0) return y.front();
  const double span = x[i] - x[i - 1];
  const double w = span > 0.0 ? (at - x[i - 1]) / span : 1.0;
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

}  // namespace shearbox::report
