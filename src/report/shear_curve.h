// The shear stage of a run's series.csv (rows with stage "shear"), one entry per record. One type
// for every reader: run folders, sweeps and compare (two types of this name once broke the ODR).
#pragma once

#include <vector>

namespace shearbox::report {

struct ShearCurve {
  std::vector<double> x_star;  // shear displacement / D
  std::vector<double> z_star;  // plate rise / D
  std::vector<double> mu_b;    // F_S / F_N
};

// y(x) by linear interpolation in a curve sorted by x (repeated x allowed; records in shear are,
// x* grows with time). The one edge rule: NaN outside [x.front(), x.back()] (and for an empty
// curve): no extrapolation; a caller that wants a curve's end values clamps `at` itself.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace shearbox::report
