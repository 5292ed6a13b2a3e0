// src/clump: mass properties against closed forms and textbook formulas, the voxel method against
// the closed forms, principal frames, clump shapes, random numbers and `shearbox clump`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "clump/clump_template.h"
#include "clump/mass_properties.h"

namespace shearbox::clump {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDensity = 2545.0;  // kg/m^3, Table 1
constexpr double kDiameter = 7.31e-3;  // m, D0 of the paper

double relative_error(double value, double reference) { return std::abs(value / reference - 1.0); }

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Textbook volume of the lens where spheres of radii r1, r2 with centres d apart intersect
// (e.g. Wolfram MathWorld, "Sphere-Sphere Intersection"); independent of the implementation's slabs.
double lens_volume(double d, double r1, double r2) {
  const double depth = r1 + r2 - d;
  return kPi * depth * depth * (d * d + 2.0 * d * r2 - 3.0 * r2 * r2 + 2.0 * d * r1 + 6.0 * r1 * r2 - 3.0 * r1 * r1) /
         (12.0 * d);
}

// Textbook spherical cap of height h of a sphere of radius r: volume, and the distance of its
// centroid from the sphere's centre.
double cap_volume(double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; }
double cap_centroid(double r, double h) { return 3.0 * (2.0 * r - h) * (2.0 * r - h) / (4.0 * (3.0 * r - h)); }

ClumpGeometry pair_geometry(double overlap) { return template_geometry(pair_template(overlap), kDiameter); }

// Two spheres of different radii, overlapping, on a tilted axis away from the origin.
ClumpGeometry unequal_pair() {
  const Eigen::Vector3d first(1.0e-3, -2.0e-3, 0.5e-3);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  return ClumpGeometry{{first, first + 4.0e-3 * axis}, {3.0e-3, 2.0e-3}};
}

// An asymmetric, off-centre clump of three overlapping spheres, in template units (D = 1).
scene::ClumpTemplate three_sphere_template() {
  scene::ClumpTemplate clump_template;
  clump_template.name = "three";
  clump_template.spheres = {scene::TemplateSphere{{0.3, 0.1, -0.2}, 1.0}, scene::TemplateSphere{{0.9, 0.4, 0.1}, 0.7},
                            scene::TemplateSphere{{0.2, 0.6, 0.3}, 0.6}};
  return clump_template;
}

void expect_proper_rotation(const Eigen::Matrix3d& axes) {
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
  EXPECT_LT((axes.transpose() * axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// The principal frame diagonalises the tensor: A^T I A = diag(moments), ascending.
void expect_principal_frame(const MassProperties& properties) {
  expect_proper_rotation(properties.principal_axes);
  const Eigen::Matrix3d diagonal =
      properties.principal_axes.transpose() * properties.inertia * properties.principal_axes;
  const Eigen::Matrix3d expected = properties.principal_moments.asDiagonal();
  EXPECT_LT((diagonal - expected).norm(), 1e-12 * properties.principal_moments.maxCoeff());
  EXPECT_LE(properties.principal_moments[0], properties.principal_moments[1]);
  EXPECT_LE(properties.principal_moments[1], properties.principal_moments[2]);
}

// ---- Closed forms -------------------------------------------------------------------------------

TEST(ClumpExact, OneSphereIsTwoFifthsMRSquared) {
  const double r = 2.5e-3;
  const MassProperties sphere = exact_mass_properties({{Eigen::Vector3d(1e-3, 2e-3, -3e-3)}, {r}}, kDensity);
  const double mass = kDensity * sphere_volume(r);
  EXPECT_NEAR(sphere.mass, mass, 1e-15 * mass);
  EXPECT_LT((sphere.centre_of_mass - Eigen::Vector3d(1e-3, 2e-3, -3e-3)).norm(), 1e-18);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(sphere.principal_moments[axis], 0.4 * mass * r * r, 1e-14 * mass * r * r);
  EXPECT_LT((sphere.inertia - 0.4 * mass * r * r * Eigen::Matrix3d::Identity()).norm(), 1e-14 * mass * r * r);
  EXPECT_EQ(sphere.principal_axes, Eigen::Matrix3d::Identity());
}

TEST(ClumpExact, TouchingSpheresAreTwoSpheresWithParallelAxes) {
  // Equal and unequal touching spheres along x: moments are those of two spheres shifted to the COM.
  for (const auto& [r1, r2] : std::vector<std::array<double, 2>>{{1e-3, 1e-3}, {1.5e-3, 0.5e-3}}) {
    const double d = r1 + r2;
    const MassProperties pair = exact_mass_properties({{Eigen::Vector3d::Zero(), Eigen::Vector3d(d, 0, 0)}, {r1, r2}}, kDensity);
    const double m1 = kDensity * sphere_volume(r1);
    const double m2 = kDensity * sphere_volume(r2);
    const double com = m2 * d / (m1 + m2);
    const double axial = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);
    const double transverse = axial + m1 * com * com + m2 * (d - com) * (d - com);
    EXPECT_NEAR(pair.mass, m1 + m2, 1e-14 * (m1 + m2));
    EXPECT_NEAR(pair.centre_of_mass.x(), com, 1e-15);
    EXPECT_NEAR(pair.principal_moments[0], axial, 1e-13 * axial);
    EXPECT_NEAR(pair.principal_moments[1], transverse, 1e-13 * transverse);
    EXPECT_NEAR(pair.principal_moments[2], transverse, 1e-13 * transverse);
    expect_principal_frame(pair);
  }
}

TEST(ClumpExact, OverlappingPairsMatchTheTextbookLensAndCaps) {
  struct Case {
    std::string name;
    ClumpGeometry geometry;
  };
  std::vector<Case> cases{{"overlap 0.25", pair_geometry(0.25)},
                          {"overlap 0.5", pair_geometry(0.5)},
                          {"overlap 0.75", pair_geometry(0.75)},
                          {"unequal", unequal_pair()}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const double r1 = c.geometry.radii[0];
    const double r2 = c.geometry.radii[1];
    const Eigen::Vector3d separation = c.geometry.centres[1] - c.geometry.centres[0];
    const double d = separation.norm();
    const MassProperties pair = exact_mass_properties(c.geometry, kDensity);
    // Union = V1 + V2 - lens.
    const double union_volume = sphere_volume(r1) + sphere_volume(r2) - lens_volume(d, r1, r2);
    EXPECT_NEAR(pair.volume, union_volume, 1e-13 * union_volume);
    EXPECT_NEAR(pair.mass, kDensity * union_volume, 1e-13 * kDensity * union_volume);
    // The lens is two caps: heights h1 (of sphere 1) and h2; the union's centroid subtracts them.
    const double h1 = (r2 - r1 + d) * (r2 + r1 - d) / (2.0 * d);
    const double h2 = (r1 - r2 + d) * (r1 + r2 - d) / (2.0 * d);
    EXPECT_NEAR(cap_volume(r1, h1) + cap_volume(r2, h2), lens_volume(d, r1, r2), 1e-13 * lens_volume(d, r1, r2));
    const double com_along_axis = (sphere_volume(r2) * d - cap_volume(r1, h1) * cap_centroid(r1, h1) -
                                   cap_volume(r2, h2) * (d - cap_centroid(r2, h2))) /
                                  union_volume;
    const Eigen::Vector3d com = c.geometry.centres[0] + com_along_axis * separation / d;
    EXPECT_LT((pair.centre_of_mass - com).norm(), 1e-12 * d);
    // The smallest moment is about the axis (a prolate clump), the other two are equal.
    EXPECT_GT(std::abs(pair.principal_axes.col(0).dot(separation / d)), 1.0 - 1e-12);
    EXPECT_NEAR(pair.principal_moments[1], pair.principal_moments[2], 1e-12 * pair.principal_moments[2]);
    expect_principal_frame(pair);
    // Moments: an independent fine voxel run (N = 160 voxels per smallest diameter; measured
    // errors there are ~0.02 %).
    const double fine_voxel = 2.0 * std::min(r1, r2) / 160.0;
    const MassProperties fine = voxel_mass_properties(c.geometry, kDensity, fine_voxel);
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_LT(relative_error(fine.principal_moments[axis], pair.principal_moments[axis]), 1e-3) << "axis " << axis;
    EXPECT_LT(relative_error(fine.volume, pair.volume), 1e-3);
  }
}

TEST(ClumpExact, DoesNotDependOnTheDirectionOfThePair) {
  const MassProperties along_x = exact_mass_properties(pair_geometry(0.25), kDensity);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.4).normalized()).toRotationMatrix();
  ClumpGeometry rotated = pair_geometry(0.25);
  for (Eigen::Vector3d& centre : rotated.centres) centre = rotation * centre;
  const MassProperties turned = exact_mass_properties(rotated, kDensity);
  EXPECT_LT((turned.principal_moments - along_x.principal_moments).norm(), 1e-12 * along_x.principal_moments.norm());
  EXPECT_LT((turned.inertia - rotation * along_x.inertia * rotation.transpose()).norm(), 1e-12 * along_x.inertia.norm());
  EXPECT_GT(std::abs(turned.principal_axes.col(0).dot(rotation.col(0))), 1.0 - 1e-12);
  expect_principal_frame(turned);
}

TEST(ClumpExact, RefusesThreeSpheresAndNestedSpheres) {
  const ClumpGeometry three = template_geometry(three_sphere_template(), kDiameter);
  EXPECT_THROW(exact_mass_properties(three, kDensity), std::invalid_argument);
  const ClumpGeometry nested{{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5e-3, 0, 0)}, {2e-3, 1e-3}};
  EXPECT_THROW(exact_mass_properties(nested, kDensity), std::invalid_argument);
  const ClumpGeometry concentric{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, {1e-3, 1e-3}};
  EXPECT_THROW(exact_mass_properties(concentric, kDensity), std::invalid_argument);
  EXPECT_THROW(exact_mass_properties({{Eigen::Vector3d::Zero()}, {-1e-3}}, kDensity), std::invalid_argument);
  EXPECT_THROW(exact_mass_properties({{Eigen::Vector3d::Zero()}, {1e-3}}, 0.0), std::invalid_argument);
}

// ---- Voxel method ---------------------------------------------------------------------------------

TEST(ClumpVoxel, WithinOnePercentMassAndTwoPercentMomentsAtTwentyVoxels) {
  struct Case {
    std::string name;
    ClumpGeometry geometry;
  };
  std::vector<Case> cases{{"one sphere", {{Eigen::Vector3d(1e-3, 0, 0)}, {0.5 * kDiameter}}},
                          {"touching", pair_geometry(0.0)},
                          {"overlap 0.25", pair_geometry(0.25)},
                          {"overlap 0.5", pair_geometry(0.5)},
                          {"overlap 0.75", pair_geometry(0.75)},
                          {"unequal", unequal_pair()}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const double smallest_diameter = 2.0 * *std::min_element(c.geometry.radii.begin(), c.geometry.radii.end());
    const MassProperties exact = exact_mass_properties(c.geometry, kDensity);
    const MassProperties voxel = voxel_mass_properties(c.geometry, kDensity, smallest_diameter / 20.0);
    EXPECT_LT(relative_error(voxel.mass, exact.mass), 0.01);
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_LT(relative_error(voxel.principal_moments[axis], exact.principal_moments[axis]), 0.02) << "axis " << axis;
    EXPECT_LT((voxel.centre_of_mass - exact.centre_of_mass).norm(), 0.01 * smallest_diameter);
    expect_principal_frame(voxel);
  }
}

TEST(ClumpVoxel, ConvergenceOfTheTwentyFivePercentPair) {
  // Centre sampling does not converge monotonically in N: each N has its own bound.
  struct Row {
    double resolution;
    double mass_bound;
    double moment_bound;
  };
  const std::vector<Row> rows{{5, 0.05, 0.10}, {10, 0.02, 0.05}, {20, 0.01, 0.02}, {40, 0.0025, 0.005}};
  const ClumpGeometry pair = pair_geometry(0.25);
  const MassProperties exact = exact_mass_properties(pair, kDensity);
  std::printf("25 %% pair, voxel vs exact (relative errors)\n   N       mass   bound    moment0  moment1  moment2  bound\n");
  for (const Row& row : rows) {
    const MassProperties voxel = voxel_mass_properties(pair, kDensity, kDiameter / row.resolution);
    const double mass_error = voxel.mass / exact.mass - 1.0;  // signed, printed
    const Eigen::Vector3d moment_errors =
        voxel.principal_moments.cwiseQuotient(exact.principal_moments) - Eigen::Vector3d::Ones();
    std::printf("%4.0f  %+7.3f%% %6.2f%%  %+7.3f%% %+7.3f%% %+7.3f%%  %5.2f%%\n", row.resolution, 100 * mass_error,
                100 * row.mass_bound, 100 * moment_errors[0], 100 * moment_errors[1], 100 * moment_errors[2],
                100 * row.moment_bound);
    EXPECT_LT(std::abs(mass_error), row.mass_bound) << "N = " << row.resolution;
    EXPECT_LT(moment_errors.cwiseAbs().maxCoeff(), row.moment_bound) << "N = " << row.resolution;
  }
}

TEST(ClumpVoxel, CountsEveryVoxelCentreInsideTheUnionOnce) {
  // The row intervals against a plain voxel-by-voxel scan of the documented grid: edge h, one
  // voxel more than the bounding box needs on each axis, centred on the box centre + h/4.
  const ClumpGeometry geometry = template_geometry(three_sphere_template(), kDiameter);
  const double h = 0.6 * kDiameter / 8.0;
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d upper = -lower;
  for (std::size_t s = 0; s < geometry.radii.size(); ++s) {
    lower = lower.cwiseMin(geometry.centres[s] - Eigen::Vector3d::Constant(geometry.radii[s]));
    upper = upper.cwiseMax(geometry.centres[s] + Eigen::Vector3d::Constant(geometry.radii[s]));
  }
  const Eigen::Vector3d grid_centre = 0.5 * (lower + upper) + Eigen::Vector3d::Constant(0.25 * h);
  std::array<int, 3> count{};
  for (int axis = 0; axis < 3; ++axis) count[axis] = static_cast<int>(std::ceil((upper[axis] - lower[axis]) / h)) + 1;
  double inside = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count[0]; ++i)
    for (int j = 0; j < count[1]; ++j)
      for (int k = 0; k < count[2]; ++k) {
        const Eigen::Vector3d point =
            grid_centre + 0.5 * h * Eigen::Vector3d(2 * i + 1 - count[0], 2 * j + 1 - count[1], 2 * k + 1 - count[2]);
        bool in_union = false;
        for (std::size_t s = 0; s < geometry.radii.size(); ++s)
          in_union = in_union || (point - geometry.centres[s]).squaredNorm() <= geometry.radii[s] * geometry.radii[s];
        if (!in_union) continue;
        inside += 1.0;
        first += point;
        points.push_back(point);
      }
  const double voxel_mass = kDensity * h * h * h;
  const Eigen::Vector3d com = first / inside;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // Eq. 3 corrected, plus each voxel's h^2/6
  for (const Eigen::Vector3d& point : points) {
    const Eigen::Vector3d r = point - com;
    inertia += voxel_mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  inertia += inside * voxel_mass * h * h / 6.0 * Eigen::Matrix3d::Identity();

  const MassProperties voxel = voxel_mass_properties(geometry, kDensity, h);
  EXPECT_DOUBLE_EQ(voxel.mass, inside * voxel_mass);
  EXPECT_LT((voxel.centre_of_mass - com).norm(), 1e-12 * kDiameter);
  EXPECT_LT((voxel.inertia - inertia).norm(), 1e-10 * inertia.norm());
}

TEST(ClumpVoxel, RefusesBadVoxelSizes) {
  const ClumpGeometry pair = pair_geometry(0.25);
  EXPECT_THROW(voxel_mass_properties(pair, kDensity, 0.0), std::invalid_argument);
  EXPECT_THROW(voxel_mass_properties(pair, kDensity, kDiameter * 1e-4), std::invalid_argument);  // 1e12 voxels
  EXPECT_THROW(voxel_mass_properties(ClumpGeometry{}, kDensity, kDiameter / 20), std::invalid_argument);
}

// Table 1's 993 pairs (25 % overlap, D uniform in [0.8, 1.2] D0, voxels of D / 20) weigh what
// their volume says: a pair of 25 % overlap is two spheres less their lens, 1.9141 (pi/6) D^3, and
// the mean of D^3 is (1.2^4 - 0.8^4) / (4 x 0.4) D0^3 = 1.04 D0^3, so 993 x 2545 kg/m^3 x 1.9141
// (pi/6) x 1.04 D0^3 = 1.029 kg. Tolerance 4.5 %: three standard deviations of the mean of D^3
// over 993 draws (1.07 % each) and the voxels' mass error at N = 20 (below 1 %, above). How long
// they take is measured by bench/clump_bench.cpp, not asserted here.
TEST(ClumpVoxel, NineHundredNinetyThreeTableOneClumpsWeighTheirVolume) {
  Random random(7);
  const scene::SizeDistribution sizes{kDiameter, 0.8, 1.2, scene::SizeDistributionKind::uniform};
  const scene::ClumpTemplate pair = pair_template(0.25);
  double total_mass = 0.0;
  for (int clump = 0; clump < 993; ++clump) {
    const double diameter = draw_diameter(sizes, random);
    total_mass += make_clump_shape(pair, diameter, kDensity, scene::MassPropertiesMethod::voxel, diameter / 20.0)
                      .mass_properties.mass;
  }
  EXPECT_NEAR(total_mass, 1.029, 0.045 * 1.029);
}

// ---- Principal frame ------------------------------------------------------------------------------

TEST(ClumpPrincipalFrame, IsAProperRotationWithAscendingMoments) {
  Random random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond turn = Eigen::Quaterniond(random.uniform(-1, 1), random.uniform(-1, 1),
                                                       random.uniform(-1, 1), random.uniform(-1, 1))
                                        .normalized();
    const Eigen::Vector3d moments(random.uniform(1, 2), random.uniform(2, 3), random.uniform(3, 4));
    MassProperties properties;
    properties.inertia = turn.toRotationMatrix() * moments.asDiagonal() * turn.toRotationMatrix().transpose();
    set_principal_frame(properties);
    EXPECT_LT((properties.principal_moments - moments).norm(), 1e-12 * moments.norm());
    expect_principal_frame(properties);
  }
}

TEST(ClumpPrincipalFrame, DegeneratePairsGetCanonicalAxes) {
  // A pair along z: the axial moment is distinct, the plane of the other two takes the template
  // axis least aligned with it (x) and completes a right-handed frame: (z, x, y).
  const ClumpGeometry along_z{{Eigen::Vector3d(0, 0, -1e-3), Eigen::Vector3d(0, 0, 1e-3)}, {1.5e-3, 1.5e-3}};
  Eigen::Matrix3d expected;
  expected << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY();
  EXPECT_LT((exact_mass_properties(along_z, kDensity).principal_axes - expected).norm(), 1e-14);
  // An oblate tensor (two equal smaller moments, equal up to rounding noise): the distinct axis x
  // goes last, the plane starts from the template axis least aligned with it: (y, x cross y = z, x).
  MassProperties oblate;
  oblate.inertia = Eigen::Vector3d(2.0, 1.0, 1.0 + 1e-12).asDiagonal();
  set_principal_frame(oblate);
  Eigen::Matrix3d expected_oblate;
  expected_oblate << Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX();
  EXPECT_LT((oblate.principal_axes - expected_oblate).norm(), 1e-14);
  expect_proper_rotation(oblate.principal_axes);
  // The template pair along x keeps the template axes.
  EXPECT_LT((exact_mass_properties(pair_geometry(0.25), kDensity).principal_axes - Eigen::Matrix3d::Identity()).norm(),
            1e-14);
}

// ---- Clump shapes ---------------------------------------------------------------------------------

TEST(ClumpTemplate, PairAndGeometryScaleWithTheDiameter) {
  const scene::ClumpTemplate pair = pair_template(0.25);
  ASSERT_EQ(pair.spheres.size(), 2u);
  EXPECT_EQ(pair.pair_overlap, 0.25);
  const ClumpGeometry geometry = template_geometry(pair, 2e-3);
  EXPECT_LT((geometry.centres[0] - Eigen::Vector3d(-0.75e-3, 0, 0)).norm(), 1e-18);
  EXPECT_LT((geometry.centres[1] - Eigen::Vector3d(0.75e-3, 0, 0)).norm(), 1e-18);
  EXPECT_EQ(geometry.radii, (std::vector<double>{1e-3, 1e-3}));
  EXPECT_THROW(pair_template(1.0), std::invalid_argument);
  EXPECT_THROW(pair_template(-0.1), std::invalid_argument);
}

TEST(ClumpTemplate, BodyOffsetsReproduceTheTemplateThroughTheBodyRotation) {
  const double diameter = 5e-3;
  const scene::ClumpTemplate three = three_sphere_template();
  const ClumpGeometry geometry = template_geometry(three, diameter);
  const ClumpShape shape = make_clump_shape(three, diameter, kDensity, scene::MassPropertiesMethod::voxel, 0.6 * diameter / 20);
  const MassProperties& properties = shape.mass_properties;
  expect_principal_frame(properties);
  EXPECT_LT((shape.template_from_body.toRotationMatrix() - properties.principal_axes).norm(), 1e-12);
  EXPECT_EQ(shape.radii, geometry.radii);
  ASSERT_EQ(shape.body_offsets.size(), geometry.centres.size());
  Eigen::Vector3d volume_weighted_offset = Eigen::Vector3d::Zero();
  for (std::size_t s = 0; s < geometry.centres.size(); ++s) {
    const Eigen::Vector3d back = properties.centre_of_mass + shape.template_from_body * shape.body_offsets[s];
    EXPECT_LT((back - geometry.centres[s]).norm(), 1e-15) << "sphere " << s;
    volume_weighted_offset += std::pow(geometry.radii[s], 3) * shape.body_offsets[s];
  }
  // The COM lies inside the clump, near the volume-weighted centre of its spheres (overlaps
  // move it a little), and the clump is off-centre: its COM is far from the template origin.
  EXPECT_LT(volume_weighted_offset.norm() / (std::pow(geometry.radii[0], 3) + std::pow(geometry.radii[1], 3) +
                                             std::pow(geometry.radii[2], 3)),
            0.05 * diameter);
  EXPECT_GT(properties.centre_of_mass.norm(), 0.2 * diameter);
  // The body frame is principal: the template tensor seen in it is diagonal.
  const Eigen::Matrix3d body_inertia =
      properties.principal_axes.transpose() * properties.inertia * properties.principal_axes;
  EXPECT_LT((body_inertia - Eigen::Matrix3d(properties.principal_moments.asDiagonal())).norm(),
            1e-12 * properties.principal_moments.maxCoeff());
}

TEST(ClumpTemplate, MethodSelectsTheComputation) {
  const scene::ClumpTemplate pair = pair_template(0.5);
  const ClumpShape exact = make_clump_shape(pair, kDiameter, kDensity, scene::MassPropertiesMethod::exact, 0.0);
  const ClumpShape voxel =
      make_clump_shape(pair, kDiameter, kDensity, scene::MassPropertiesMethod::voxel, kDiameter / 20);
  EXPECT_DOUBLE_EQ(exact.mass_properties.mass, exact_mass_properties(pair_geometry(0.5), kDensity).mass);
  EXPECT_NE(voxel.mass_properties.mass, exact.mass_properties.mass);
  EXPECT_LT(relative_error(voxel.mass_properties.mass, exact.mass_properties.mass), 0.01);
  EXPECT_EQ(exact.diameter, kDiameter);
  EXPECT_THROW(make_clump_shape(pair, kDiameter, kDensity, scene::MassPropertiesMethod::voxel, 0.0),
               std::invalid_argument);
}

// ---- Random numbers -------------------------------------------------------------------------------

TEST(ClumpRandom, IsSplitmix64AndDeterministic) {
  // Reference outputs of splitmix64 for seed 1234567 (Vigna's splitmix64.c, checked in Python).
  Random random(1234567);
  EXPECT_EQ(random.next_u64(), 6457827717110365317ULL);
  EXPECT_EQ(random.next_u64(), 3203168211198807973ULL);
  EXPECT_EQ(random.next_u64(), 9817491932198370423ULL);
  Random again(1234567);
  EXPECT_DOUBLE_EQ(again.uniform01(), 0.3500795420214081);
  const std::uint64_t saved = again.state();
  const double next = again.uniform01();
  again.set_state(saved);
  EXPECT_EQ(again.uniform01(), next);
}

TEST(ClumpRandom, Uniform01IsInTheHalfOpenUnitInterval) {
  Random random(42);
  double smallest = 1.0;
  double largest = 0.0;
  double sum = 0.0;
  constexpr int kDraws = 100000;
  for (int draw = 0; draw < kDraws; ++draw) {
    const double u = random.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    smallest = std::min(smallest, u);
    largest = std::max(largest, u);
    sum += u;
  }
  EXPECT_LT(smallest, 1e-3);
  EXPECT_GT(largest, 1.0 - 1e-3);
  EXPECT_NEAR(sum / kDraws, 0.5, 0.005);  // 5.5 standard errors of the mean
}

TEST(ClumpRandom, DrawDiameterStaysInItsRange) {
  Random random(3);
  const scene::SizeDistribution uniform{2e-3, 0.8, 1.2, scene::SizeDistributionKind::uniform};
  double smallest = 1.0;
  double largest = 0.0;
  for (int draw = 0; draw < 10000; ++draw) {
    const double diameter = draw_diameter(uniform, random);
    ASSERT_GE(diameter, 0.8 * 2e-3);
    ASSERT_LE(diameter, 1.2 * 2e-3);
    smallest = std::min(smallest, diameter);
    largest = std::max(largest, diameter);
  }
  EXPECT_LT(smallest, 0.81 * 2e-3);
  EXPECT_GT(largest, 1.19 * 2e-3);
  const scene::SizeDistribution constant{2e-3, 0.8, 1.2, scene::SizeDistributionKind::constant};
  EXPECT_EQ(draw_diameter(constant, random), 2e-3);
}

// ---- shearbox clump -------------------------------------------------------------------------------

struct CommandResult {
  int exit_code;
  std::string output;
};

CommandResult run_shearbox(const std::string& arguments) {
  const std::string command = std::string(SHEARBOX_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string output;
  std::array<char, 4096> buffer{};
  while (const std::size_t read = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), read);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

TEST(ClumpCommand, PrintsThePaperPairAsJson) {
  const CommandResult result = run_shearbox("clump --overlap 0.25 --diameter 7.31e-3 --density 2545");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json report = nlohmann::json::parse(result.output);
  EXPECT_EQ(report.at("method"), "voxel");
  EXPECT_NEAR(report.at("voxel_size").get<double>(), 7.31e-3 / 20, 1e-15);
  EXPECT_NEAR(report.at("mass").get<double>(), 0.996e-3, 0.005e-3);  // NOTES.md: 0.996 g
  EXPECT_EQ(report.at("center_of_mass").size(), 3u);
  EXPECT_EQ(report.at("principal_moments").size(), 3u);
  EXPECT_EQ(report.at("principal_axes").size(), 3u);

  const CommandResult exact = run_shearbox("clump --overlap 0.25 --diameter 7.31e-3 --density 2545 --method exact");
  ASSERT_EQ(exact.exit_code, 0) << exact.output;
  const nlohmann::json exact_report = nlohmann::json::parse(exact.output);
  EXPECT_TRUE(exact_report.at("voxel_size").is_null());
  EXPECT_NEAR(exact_report.at("mass").get<double>(), exact_mass_properties(pair_geometry(0.25), kDensity).mass, 1e-15);
}

TEST(ClumpCommand, RefusesBadOptionsWithExitTwoNamingTheOption) {
  const std::vector<std::array<std::string, 2>> cases{
      {"--overlap 1 --diameter 7.31e-3 --density 2545", "--overlap"},
      {"--overlap 0.25 --diameter -1 --density 2545", "--diameter"},
      {"--overlap 0.25 --diameter 7.31e-3 --density 0", "--density"},
      {"--overlap 0.25 --diameter 7.31e-3 --density 2545 --resolution 3", "--resolution"},
      {"--overlap 0.25 --diameter 7.31e-3 --density 2545 --method grid", "--method"}};
  for (const auto& [arguments, option] : cases) {
    const CommandResult result = run_shearbox("clump " + arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    EXPECT_NE(result.output.find(option), std::string::npos) << result.output;
  }
}

}  // namespace
}  // namespace shearbox::clump
