#include "report/welch_interval.h"

#include <array>
#include <cmath>

namespace shearbox::report {

SampleSummary summarize(const std::vector<double>& values) {
  SampleSummary s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (const double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return s;
}

// t_{0.975} for 1..30 degrees of freedom (the standard table), then the large-df expansion
// t = z + (z^3 + z) / (4 nu) + (5 z^5 + 16 z^3 + 3 z) / (96 nu^2), z = 1.959964 (Abramowitz and
// Stegun 26.7.5), within 1e-4 of the exact value above 30. A short table is enough: compare
// runs a handful of seeds, so nu is small; non-integer nu is interpolated linearly in 1 / nu.
double student_t_975(double nu) {
  static constexpr std::array<double, 30> table{
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (nu < 1.0) nu = 1.0;
  if (nu > 30.0) {
    const double z = 1.959964, z3 = z * z * z, z5 = z3 * z * z;
    return z + (z3 + z) / (4.0 * nu) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu);
  }
  const int lo = static_cast<int>(std::floor(nu));
  if (lo >= 30) return table[29];
  const double w = (1.0 / lo - 1.0 / nu) / (1.0 / lo - 1.0 / (lo + 1));
  return table[static_cast<std::size_t>(lo - 1)] * (1.0 - w) + table[static_cast<std::size_t>(lo)] * w;
}

WelchDifference welch_difference(const SampleSummary& a, const SampleSummary& b) {
  WelchDifference d;
  d.difference = b.mean - a.mean;
  if (a.count < 2 || b.count < 2) return d;
  const double va = a.standard_deviation * a.standard_deviation / a.count;
  const double vb = b.standard_deviation * b.standard_deviation / b.count;
  if (va + vb <= 0.0) return d;
  d.degrees_of_freedom = (va + vb) * (va + vb) / (va * va / (a.count - 1) + vb * vb / (b.count - 1));
  d.half_width = student_t_975(d.degrees_of_freedom) * std::sqrt(va + vb);
  d.defined = true;
  return d;
}

}  // namespace shearbox::report
