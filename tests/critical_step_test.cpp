// The critical step's rotational compliance: the cheap bound that lets critical_time_step skip
// eigen solves must never fall below the solved value (else a skipped point could have raised the
// maximum and the limit would change), and must stay within its stated millionth (else it would
// skip nothing). Points and inertias over ten decades, with the degenerate cases (a point on a
// principal axis, equal moments: equal eigenvalues) among them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/time_step.h"

namespace shearbox {
namespace {

TEST(CriticalStep, TheComplianceBoundHoldsAndIsTight) {
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> decades(-5.0, 5.0);
  int degenerate = 0;
  double loosest = 0.0;  // largest (bound - solved) / solved
  for (int i = 0; i < 200000; ++i) {
    Eigen::Vector3d p(unit(random), unit(random), unit(random));
    Eigen::Vector3d inverse_inertia(std::pow(10.0, decades(random)), std::pow(10.0, decades(random)),
                                    std::pow(10.0, decades(random)));
    if (i % 4 == 1) p[i % 3] = 0.0;                                                   // in a principal plane
    if (i % 4 == 2) p = p.x() * Eigen::Vector3d::Unit(i % 3);                         // on a principal axis
    if (i % 8 == 3) inverse_inertia.setConstant(inverse_inertia.x());                 // a sphere's moments
    if (i % 8 == 7) inverse_inertia[(i / 8) % 3] = inverse_inertia[(i / 8 + 1) % 3];  // two equal
    degenerate += i % 4 != 0;
    p *= std::pow(10.0, decades(random));
    const double solved = core::rotational_compliance(p, inverse_inertia);
    const double bound = core::rotational_compliance_bound(p, inverse_inertia);
    ASSERT_GE(bound, solved) << "p = (" << p.transpose() << "), I^-1 = (" << inverse_inertia.transpose() << ")";
    if (solved > 0.0) loosest = std::max(loosest, (bound - solved) / solved);
  }
  std::printf("[critical step] 200000 points (%d degenerate): the bound is at most %.3g above the solve\n", degenerate,
              loosest);
  EXPECT_LT(loosest, 2.5e-6) << "the bound must stay within its millionth of trace (<= 2 of the eigenvalue)";
}

}  // namespace
}  // namespace shearbox
