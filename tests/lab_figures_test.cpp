// The lab's figures of a shear curve (lab_figures.h) and the fabric of contact normals
// (fabric.h), on hand-made curves and packings with closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "protocol/fabric.h"
#include "protocol/lab_figures.h"

namespace shearbox {
namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

// x from 0 to S in `count` records; z, tau and sigma as the functions give.
template <class Z, class Tau, class Sigma>
std::vector<protocol::ShearPathPoint> curve(double S, int count, Z z, Tau tau, Sigma sigma) {
  std::vector<protocol::ShearPathPoint> path;
  for (int i = 0; i <= count; ++i) {
    const double x = S * i / count;
    path.push_back({x, z(x), sigma(x), tau(x)});
  }
  return path;
}

TEST(LabFigures, PsiMaxOfALinearDilationIsItsSlopesAngle) {
  const double slope = 0.12;
  const auto path = curve(5e-3, 500, [&](double x) { return slope * x; }, [](double) { return 1e4; },
                          [](double) { return 5e4; });
  const protocol::LabFigures lab = protocol::lab_figures(path, 5e-3, 0.2);
  // A least-squares slope of exact points on a line is the line's slope to rounding.
  EXPECT_NEAR(lab.psi_max_deg, std::atan(slope) * kDegree, 1e-9);
}

TEST(LabFigures, PsiMaxFindsTheSteepestStretchOnceTheWindowIsPastAKink) {
  // Contraction at slope -0.05 up to 1 mm, then dilation at 0.2: the smoothing window (h = 0.05 S
  // = 0.25 mm) straddles the kink only near it, so the largest angle is the second slope's.
  const double kink = 1e-3;
  const auto z = [&](double x) { return x < kink ? -0.05 * x : -0.05 * kink + 0.2 * (x - kink); };
  const auto path = curve(5e-3, 500, z, [](double) { return 0.0; }, [](double) { return 1.0; });
  const protocol::MaxDilationAngle psi = protocol::max_dilation_angle(path, 0.25e-3);
  EXPECT_NEAR(psi.psi_deg, std::atan(0.2) * kDegree, 1e-9);
  EXPECT_GE(psi.shear_displacement, kink + 0.25e-3 - 1e-12);
}

TEST(LabFigures, PeakAndResidualOfAPrescribedCurve) {
  // tau rises to 40 kPa at x = S/4 and falls linearly to 25 kPa at S; sigma = 50 kPa + 2e6 x (a
  // constant-stiffness-like rise). S = 2^-7 m and 512 records put every x and the residual's
  // start (the last quarter, records 384 .. 512) exactly on the grid.
  const double S = 1.0 / 128.0;
  const auto tau = [&](double x) { return x <= S / 4 ? 4e4 * x / (S / 4) : 4e4 - 1.5e4 * (x - S / 4) / (0.75 * S); };
  const auto sigma = [](double x) { return 5e4 + 2e6 * x; };
  const auto path = curve(S, 512, [](double) { return 0.0; }, tau, sigma);
  const protocol::LabFigures lab = protocol::lab_figures(path, S, 0.25);
  EXPECT_DOUBLE_EQ(lab.tau_peak, 4e4);
  EXPECT_DOUBLE_EQ(lab.shear_displacement_at_peak, S / 4);
  EXPECT_DOUBLE_EQ(lab.sigma_peak, sigma(S / 4));
  EXPECT_NEAR(lab.phi_peak_deg, std::atan(4e4 / sigma(S / 4)) * kDegree, 1e-9);
  // Both are linear over the residual stretch: their means are the values at its middle, 7S/8.
  EXPECT_NEAR(lab.tau_residual, tau(7 * S / 8), 1e-8);
  EXPECT_NEAR(lab.sigma_residual, sigma(7 * S / 8), 1e-8);
  EXPECT_NEAR(lab.phi_residual_deg, std::atan(tau(7 * S / 8) / sigma(7 * S / 8)) * kDegree, 1e-9);
  EXPECT_DOUBLE_EQ(lab.psi_max_deg, 0.0);
}

protocol::ContactView contact(int a, int b, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return {from, to, 1.0, a, b};
}

TEST(Fabric, HandBuiltPackingEqualsTheClosedForm) {
  // Five bodies, four clump pairs in contact (body 4 has none):
  //   0-1  along x (one sphere contact)
  //   1-2  along x, merged from two sphere contacts at +-45 degrees in the xy plane
  //   2-3  along (cos 30, 0, sin 30), given from body 3 to body 2 (reversed)
  //   3-0  along z
  // plus a wall contact, left out. F = (1/4) sum n n^T.
  const double c = std::cos(std::numbers::pi / 6.0);
  const double s = std::sin(std::numbers::pi / 6.0);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const std::vector<protocol::ContactView> contacts{
      contact(0, 1, o, {2e-3, 0, 0}),
      contact(1, 2, {1, 1, 1}, Eigen::Vector3d(1, 1, 1) + Eigen::Vector3d(1e-3, 1e-3, 0)),
      contact(1, 2, {1, 1, 1}, Eigen::Vector3d(1, 1, 1) + Eigen::Vector3d(1e-3, -1e-3, 0)),
      contact(3, 2, o, {-c * 3e-3, 0, -s * 3e-3}),
      contact(3, 0, o, {0, 0, 5e-3}),
      contact(2, protocol::kWallBody, o, {0, 1e-3, 0}),
  };
  const protocol::FabricFigures fabric = protocol::measure_fabric(contacts, 5);
  const double xx = (2.0 + c * c) / 4.0;
  const double zz = (1.0 + s * s) / 4.0;
  const double xz = c * s / 4.0;
  EXPECT_EQ(fabric.contacts, 4);
  EXPECT_DOUBLE_EQ(fabric.coordination, 2.0 * 4.0 / 5.0);
  const double tol = 1e-14;
  EXPECT_NEAR(fabric.tensor[0], xx, tol);
  EXPECT_NEAR(fabric.tensor[1], 0.0, tol);
  EXPECT_NEAR(fabric.tensor[2], zz, tol);
  EXPECT_NEAR(fabric.tensor[3], 0.0, tol);
  EXPECT_NEAR(fabric.tensor[4], xz, tol);
  EXPECT_NEAR(fabric.tensor[5], 0.0, tol);
  // Deviator D = F - I/3; a = sqrt(3/2 D:D).
  const double dxx = xx - 1.0 / 3.0;
  const double dyy = -1.0 / 3.0;
  const double dzz = zz - 1.0 / 3.0;
  EXPECT_NEAR(fabric.anisotropy, std::sqrt(1.5 * (dxx * dxx + dyy * dyy + dzz * dzz + 2.0 * xz * xz)), 1e-12);
  // The xz block's larger eigenvalue and its direction at angle theta from x, tan 2 theta = 2 F_xz / (F_xx - F_zz).
  const double mean = 0.5 * (xx + zz);
  const double radius = std::hypot(0.5 * (xx - zz), xz);
  EXPECT_NEAR(fabric.principal_value, mean + radius, 1e-12);
  const double theta = 0.5 * std::atan2(2.0 * xz, xx - zz);
  EXPECT_NEAR(fabric.principal_direction[0], std::cos(theta), 1e-12);
  EXPECT_NEAR(fabric.principal_direction[1], 0.0, 1e-12);
  EXPECT_NEAR(fabric.principal_direction[2], std::sin(theta), 1e-12);
}

TEST(Fabric, IsotropicNormalsHaveNoAnisotropy) {
  // The three axes once each: F = I / 3.
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  std::vector<protocol::ContactView> contacts;
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 3; ++i) contacts.push_back(contact(i, i + 1, o, axes[i]));
  const protocol::FabricFigures fabric = protocol::measure_fabric(contacts, 4);
  EXPECT_NEAR(fabric.anisotropy, 0.0, 1e-15);
  EXPECT_NEAR(fabric.principal_value, 1.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace shearbox
