// The elementary cases on LIGGGHTS (adapters/liggghts/liggghts_elementary.h): the same set-ups as
// the in-process engines, each a small deck run by Debian's liggghts, scored against the same
// closed forms (src/protocol/elementary_cases.h). Labelled `slow` with the LIGGGHTS runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_test_support.h"
#include "liggghts/liggghts_elementary.h"
#include "elementary_tolerance.h"

namespace shearbox {
namespace {

using testing_support::elementary_tolerance;

TEST(LiggghtsElementary, EveryCaseMeetsItsClosedForm) {
  testing_support::TempDirectory scratch("liggghts_elementary");
  scene::DemNumerics numerics;  // the defaults: time_step_fraction 0.2 of each world's critical step
  const std::vector<protocol::ElementaryResult> results =
      liggghts::run_liggghts_elementary_cases({}, numerics, {}, scratch.path());
  ASSERT_EQ(results.size(), 9u);
  // Hertz-Mindlin with the DEM's damping at the DEM's step, so the DEM's tolerances
  // (tests/elementary_cases_test.cpp): restitution 4 % at 0.2 of the critical step (a contact of
  // 23-40 steps; 3 % for e = 0.5), oblique 2 %, incline: sticks within 1e-3 of the foot radius,
  // slides within 2 %; column 0.5 %.
  const std::vector<std::pair<std::string, double>> table{{"drop e=0.5", 0.03}, {"drop", 0.04},
                                                          {"oblique", 0.02},    {"incline mu=0.5 tan=0.4", 1e-3},
                                                          {"incline", 0.02},    {"column", 0.005}};
  for (const protocol::ElementaryResult& r : results) {
    std::printf("[elementary liggghts] %-40s %-45s expected %.6g measured %.6g error %.2e steps %lld %s\n",
                r.name.c_str(), r.quantity.c_str(), r.expected, r.measured, r.error, static_cast<long long>(r.steps),
                r.note.c_str());
    EXPECT_TRUE(r.finished) << r.name << ": " << r.note;
    EXPECT_LT(r.error, elementary_tolerance(r.name, table)) << r.name << " " << r.quantity << ": measured " << r.measured
                                                 << ", expected " << r.expected;
    EXPECT_GT(r.steps, 0) << r.name;
    EXPECT_TRUE(std::isnan(r.max_overlap_ratio)) << r.name << ": not measured on LIGGGHTS, so absent";
  }
}

// A LIGGGHTS that cannot run (a missing executable) leaves every case unfinished with the reason.
TEST(LiggghtsElementary, ALiggghtsFailureIsReportedNotThrown) {
  testing_support::TempDirectory scratch("liggghts_elementary_failure");
  liggghts::LaunchOptions launch;
  launch.executable = "/nonexistent/liggghts";
  const std::vector<protocol::ElementaryResult> results =
      liggghts::run_liggghts_elementary_cases({}, scene::DemNumerics{}, launch, scratch.path());
  ASSERT_EQ(results.size(), 9u);
  for (const protocol::ElementaryResult& r : results) {
    EXPECT_FALSE(r.finished) << r.name;
    EXPECT_NE(r.note.find("LIGGGHTS"), std::string::npos) << r.note;
  }
}

}  // namespace
}  // namespace shearbox
