// The confidence interval of `shearbox compare --seeds`: Welch's t against hand-worked cases.
#include "report/welch_interval.h"

#include <gtest/gtest.h>

namespace shearbox::report {
namespace {

TEST(WelchInterval, EqualSpreadsOfThreeGiveFourDegreesOfFreedom) {
  // a = {-1, 0, 1}, b = {1, 2, 3}: sd 1 each, so s^2/n = 1/3 each, nu = (2/3)^2 / (2 (1/3)^2 / 2) = 4,
  // half width = t_{0.975, 4} sqrt(2/3) = 2.7764 x 0.81650 = 2.26693.
  const WelchDifference d = welch_difference(summarize({-1.0, 0.0, 1.0}), summarize({1.0, 2.0, 3.0}));
  ASSERT_TRUE(d.defined);
  EXPECT_DOUBLE_EQ(d.difference, 2.0);
  EXPECT_NEAR(d.degrees_of_freedom, 4.0, 1e-12);
  EXPECT_NEAR(d.half_width, 2.26693, 1e-4);
}

TEST(WelchInterval, TheQuantileMatchesTheTableAndTendsToTheNormal) {
  EXPECT_NEAR(student_t_975(1.0), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_975(10.0), 2.2281, 1e-4);
  EXPECT_NEAR(student_t_975(60.0), 2.0003, 2e-4);   // tables: 2.0003
  EXPECT_NEAR(student_t_975(1e9), 1.95996, 1e-5);
  // Between table entries it lies between them.
  EXPECT_LT(student_t_975(4.5), student_t_975(4.0));
  EXPECT_GT(student_t_975(4.5), student_t_975(5.0));
}

TEST(WelchInterval, OneValueOrNoSpreadLeavesTheIntervalUndefined) {
  EXPECT_FALSE(welch_difference(summarize({1.0}), summarize({1.0, 2.0})).defined);
  EXPECT_FALSE(welch_difference(summarize({1.0, 1.0}), summarize({2.0, 2.0})).defined);
}

}  // namespace
}  // namespace shearbox::report
