// The difference of two means with a 95 % confidence interval by Welch's t-test (unequal
// variances, Welch-Satterthwaite degrees of freedom): how `shearbox compare --seeds` says
// whether two engines differ by more than the packing spread.
#pragma once

#include <vector>

namespace shearbox::report {

struct SampleSummary {
  int count = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // sample (n - 1); 0 for one value
};
SampleSummary summarize(const std::vector<double>& values);

struct WelchDifference {
  double difference = 0.0;          // mean(b) - mean(a)
  double half_width = 0.0;          // of the 95 % interval: difference +- half_width
  double degrees_of_freedom = 0.0;  // Welch-Satterthwaite
  bool defined = false;             // both samples have >= 2 values and some spread
};
WelchDifference welch_difference(const SampleSummary& a, const SampleSummary& b);

// The two-sided 95 % quantile of Student's t with `degrees_of_freedom` (>= 1), t_{0.975}.
double student_t_975(double degrees_of_freedom);

}  // namespace shearbox::report
