// Mass properties of a union of spheres: the paper's voxel sums (Eqs. 1-3, corrected in
// NOTES.md) for any clump, closed forms for one or two spheres, and the principal frame.
#include "clump/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shearbox::clump {
namespace {

// Two principal moments closer than this fraction of the largest are taken as equal, so that the
// axes of a symmetric clump do not depend on rounding.
constexpr double kDegenerateMomentTolerance = 1e-9;
// Shift of the voxel grid from the bounding-box centre, in voxels, on each axis. A grid placed
// symmetrically about the box puts sphere centres on voxel corners (or centres), where the
// sampling errors of the eight octants of a sphere add up; a quarter-voxel shift makes them largely
// cancel. Measured for the 25 % pair at N = 20 (docs/clump.md): mass error 0.63 % -> 0.16 %,
// largest moment error 1.7 % -> 0.65 %. The price: a symmetric clump's tensor gets off-diagonal
// terms of ~1e-4 of its moments, so its principal axes may turn within a (nearly) degenerate plane.
constexpr double kGridShift = 0.25;
// Refuses grids that would run for minutes (a voxel size far too small for the clump).
constexpr double kMaxVoxelCount = 1e9;

void check_geometry(const ClumpGeometry& geometry, double density) {
  if (geometry.centres.empty()) throw std::invalid_argument("clump geometry: no spheres");
  if (geometry.centres.size() != geometry.radii.size())
    throw std::invalid_argument("clump geometry: " + std::to_string(geometry.centres.size()) + " centres but " +
                                std::to_string(geometry.radii.size()) + " radii");
  for (std::size_t s = 0; s < geometry.radii.size(); ++s)
    if (!(geometry.radii[s] > 0.0))
      throw std::invalid_argument("clump geometry: radius of sphere " + std::to_string(s) + " must be > 0 (got " +
                                  std::to_string(geometry.radii[s]) + ")");
  if (!(density > 0.0)) throw std::invalid_argument("density must be > 0 (got " + std::to_string(density) + ")");
}

// ---- Voxel sums -------------------------------------------------------------------------------

// A grid of cubic voxels of edge h covering the bounding box of the union, n[a] voxels along axis
// a, centred on the box centre shifted by h/4 on every axis (kGridShift). Voxel i along axis a has
// its centre at centre[a] + k h/2 with the integer k = 2i + 1 - n[a]; the moments are summed on
// these integers, exactly, and scaled at the end.
struct VoxelGrid {
  Eigen::Vector3d centre;
  std::array<std::int64_t, 3> count;
  double h;

  std::int64_t doubled_offset(int axis, std::int64_t index) const { return 2 * index + 1 - count[axis]; }
  double coordinate(int axis, std::int64_t index) const {
    return centre[axis] + static_cast<double>(doubled_offset(axis, index)) * (0.5 * h);
  }
};

VoxelGrid make_grid(const ClumpGeometry& geometry, double voxel_size) {
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  for (std::size_t s = 0; s < geometry.centres.size(); ++s) {
    lower = lower.cwiseMin(geometry.centres[s] - Eigen::Vector3d::Constant(geometry.radii[s]));
    upper = upper.cwiseMax(geometry.centres[s] + Eigen::Vector3d::Constant(geometry.radii[s]));
  }
  VoxelGrid grid{0.5 * (lower + upper) + Eigen::Vector3d::Constant(kGridShift * voxel_size), {}, voxel_size};
  double voxel_count = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    // One voxel more than the extent needs, so that the shifted grid still covers the box.
    const double cells = std::ceil((upper[axis] - lower[axis]) / voxel_size) + 1.0;
    voxel_count *= cells;
    grid.count[axis] = static_cast<std::int64_t>(std::min(cells, kMaxVoxelCount));
  }
  if (voxel_count > kMaxVoxelCount)
    throw std::invalid_argument("voxel size " + std::to_string(voxel_size) + " m gives " +
                                std::to_string(voxel_count) + " voxels for this clump (limit 1e9): use a larger one");
  return grid;
}

// Exact integer sums over the voxels inside the union: count, sum of k and sum of k k^T, with k
// the doubled offsets of VoxelGrid.
struct VoxelMoments {
  std::int64_t count = 0;
  Eigen::Matrix<std::int64_t, 3, 1> first = Eigen::Matrix<std::int64_t, 3, 1>::Zero();
  Eigen::Matrix<std::int64_t, 3, 3> second = Eigen::Matrix<std::int64_t, 3, 3>::Zero();
};

struct IndexRun {
  std::int64_t first;
  std::int64_t last;  // inclusive
};

// The voxels of the row (iy, iz) whose centre lies inside sphere s: the x interval is computed
// analytically, then its ends are settled with the same test as a voxel-by-voxel scan, so that
// the semantics stay "centre inside the sphere" whatever the rounding of the square root.
std::optional<IndexRun> row_run_in_sphere(const VoxelGrid& grid, const Eigen::Vector3d& centre, double radius,
                                          std::int64_t iy, std::int64_t iz) {
  const double dy = grid.coordinate(1, iy) - centre.y();
  const double dz = grid.coordinate(2, iz) - centre.z();
  const double radial_squared = dy * dy + dz * dz;
  const double radius_squared = radius * radius;
  if (radial_squared > radius_squared) return std::nullopt;
  const auto inside = [&](std::int64_t ix) {
    const double dx = grid.coordinate(0, ix) - centre.x();
    return dx * dx + radial_squared <= radius_squared;
  };
  const double half_chord = std::sqrt(radius_squared - radial_squared);
  const double x_origin = grid.centre.x() - 0.5 * grid.h * static_cast<double>(grid.count[0]);
  const std::int64_t last_index = grid.count[0] - 1;
  const auto clamp_index = [&](double index) {
    return static_cast<std::int64_t>(std::clamp(index, 0.0, static_cast<double>(last_index)));
  };
  IndexRun run{clamp_index(std::ceil((centre.x() - half_chord - x_origin) / grid.h - 0.5)),
               clamp_index(std::floor((centre.x() + half_chord - x_origin) / grid.h - 0.5))};
  while (run.first <= run.last && !inside(run.first)) ++run.first;
  while (run.first > 0 && inside(run.first - 1)) --run.first;
  while (run.last >= run.first && !inside(run.last)) --run.last;
  while (run.last < last_index && inside(run.last + 1)) ++run.last;
  if (run.first > run.last) return std::nullopt;
  return run;
}

// Adds the union of the runs of one row to the moments (runs are sorted and merged so that a voxel
// inside several spheres counts once).
void add_row(const VoxelGrid& grid, std::int64_t iy, std::int64_t iz, std::vector<IndexRun>& runs,
             VoxelMoments& moments) {
  std::sort(runs.begin(), runs.end(), [](const IndexRun& a, const IndexRun& b) { return a.first < b.first; });
  std::int64_t row_count = 0;
  std::int64_t row_sum_x = 0;
  std::int64_t row_sum_xx = 0;
  std::int64_t next_unvisited = 0;
  for (const IndexRun& run : runs) {
    for (std::int64_t ix = std::max(run.first, next_unvisited); ix <= run.last; ++ix) {
      const std::int64_t kx = grid.doubled_offset(0, ix);
      ++row_count;
      row_sum_x += kx;
      row_sum_xx += kx * kx;
    }
    next_unvisited = std::max(next_unvisited, run.last + 1);
  }
  const std::int64_t ky = grid.doubled_offset(1, iy);
  const std::int64_t kz = grid.doubled_offset(2, iz);
  moments.count += row_count;
  moments.first += Eigen::Matrix<std::int64_t, 3, 1>(row_sum_x, row_count * ky, row_count * kz);
  Eigen::Matrix<std::int64_t, 3, 3> row_second;
  row_second << row_sum_xx, row_sum_x * ky, row_sum_x * kz,  //
      row_sum_x * ky, row_count * ky * ky, row_count * ky * kz,  //
      row_sum_x * kz, row_count * ky * kz, row_count * kz * kz;
  moments.second += row_second;
}

// Inertia about the centre of mass of a body of mass m whose second central moment per unit mass
// is `covariance` (C = <(x - X)(x - X)^T>, m^2): I = m (tr(C) 1 - C), Eq. 3 corrected in NOTES.md.
Eigen::Matrix3d inertia_from_covariance(double mass, const Eigen::Matrix3d& covariance) {
  return mass * (covariance.trace() * Eigen::Matrix3d::Identity() - covariance);
}

// The sign that makes the largest component positive (the first of equal ones), so that an axis
// does not flip with rounding.
Eigen::Vector3d with_canonical_sign(const Eigen::Vector3d& axis) {
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  return axis[largest] < 0.0 ? Eigen::Vector3d(-axis) : axis;
}

// ---- Closed forms -------------------------------------------------------------------------------

// Moments of the part of a sphere of radius r between the planes t = t_from and t = t_to, t the
// coordinate along an axis through its centre; obtained by integrating disks of radius^2 r^2 - t^2.
struct SphereSlab {
  double volume = 0.0;         // integral of dV
  double axial_first = 0.0;    // integral of t dV
  double axial_second = 0.0;   // integral of t^2 dV
  double radial_second = 0.0;  // integral of rho^2 dV, rho the distance to the axis
};

SphereSlab sphere_slab(double r, double t_from, double t_to) {
  const double pi = std::numbers::pi;
  const double r2 = r * r;
  const auto antiderivatives = [&](double t) {
    const double t2 = t * t;
    return SphereSlab{pi * t * (r2 - t2 / 3.0),                                //
                      pi * t2 * (r2 / 2.0 - t2 / 4.0),                         //
                      pi * t2 * t * (r2 / 3.0 - t2 / 5.0),                     //
                      0.5 * pi * t * (r2 * r2 - 2.0 * r2 * t2 / 3.0 + t2 * t2 / 5.0)};
  };
  const SphereSlab upper = antiderivatives(t_to);
  const SphereSlab lower = antiderivatives(t_from);
  return SphereSlab{upper.volume - lower.volume, upper.axial_first - lower.axial_first,
                    upper.axial_second - lower.axial_second, upper.radial_second - lower.radial_second};
}

// A slab of one sphere whose centre sits at `centre_offset` along the clump's axis.
struct AxialPiece {
  double centre_offset;
  SphereSlab slab;
};

}  // namespace

MassProperties voxel_mass_properties(const ClumpGeometry& geometry, double density, double voxel_size) {
  check_geometry(geometry, density);
  if (!(voxel_size > 0.0))
    throw std::invalid_argument("voxel size must be > 0 (got " + std::to_string(voxel_size) + ")");
  const VoxelGrid grid = make_grid(geometry, voxel_size);

  // Rows along x: for each (y, z) the voxels inside each sphere form an interval.
  VoxelMoments moments;
  std::vector<IndexRun> runs;
  runs.reserve(geometry.centres.size());
  for (std::int64_t iz = 0; iz < grid.count[2]; ++iz) {
    for (std::int64_t iy = 0; iy < grid.count[1]; ++iy) {
      runs.clear();
      for (std::size_t s = 0; s < geometry.centres.size(); ++s)
        if (const auto run = row_run_in_sphere(grid, geometry.centres[s], geometry.radii[s], iy, iz))
          runs.push_back(*run);
      if (!runs.empty()) add_row(grid, iy, iz, runs, moments);
    }
  }
  if (moments.count == 0)
    throw std::invalid_argument("voxel size " + std::to_string(voxel_size) +
                                " m leaves no voxel centre inside the clump: use a smaller one");

  const double count = static_cast<double>(moments.count);
  const double half_h = 0.5 * voxel_size;
  MassProperties properties;
  properties.volume = count * voxel_size * voxel_size * voxel_size;  // Eq. 1 (over rho)
  properties.mass = density * properties.volume;                     // Eq. 1
  const Eigen::Vector3d mean_offset = moments.first.cast<double>() / count;  // in units of h/2
  properties.centre_of_mass = grid.centre + half_h * mean_offset;           // Eq. 2, corrected
  const Eigen::Matrix3d covariance =
      (moments.second.cast<double>() / count - mean_offset * mean_offset.transpose()) * (half_h * half_h);
  // Eq. 3 corrected (NOTES.md), plus each voxel's own inertia about its centre, m h^2 / 6.
  properties.inertia = inertia_from_covariance(properties.mass, covariance) +
                       properties.mass * voxel_size * voxel_size / 6.0 * Eigen::Matrix3d::Identity();
  set_principal_frame(properties);
  return properties;
}

MassProperties exact_mass_properties(const ClumpGeometry& geometry, double density) {
  check_geometry(geometry, density);
  if (geometry.centres.size() > 2)
    throw std::invalid_argument("exact mass properties: " + std::to_string(geometry.centres.size()) +
                                " spheres, the closed forms cover one or two (use the voxel method)");

  // Both cases are axisymmetric about an axis through the first centre. Two spheres: the radical
  // plane (the plane of the circle where the surfaces meet) at `plane` from the first centre splits
  // the union into sphere 1 minus its cap beyond the plane and sphere 2 minus its cap before it, that
  // is V1 + V2 - lens, the lens being the two caps. Disjoint or touching spheres have the plane
  // outside both (or on the contact point), so the same clamped slabs are then whole spheres.
  const Eigen::Vector3d origin = geometry.centres[0];
  const double r1 = geometry.radii[0];
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::vector<AxialPiece> pieces;
  if (geometry.centres.size() == 1) {
    pieces.push_back({0.0, sphere_slab(r1, -r1, r1)});
  } else {
    const double r2 = geometry.radii[1];
    const Eigen::Vector3d separation = geometry.centres[1] - origin;
    const double distance = separation.norm();
    if (distance + std::min(r1, r2) <= std::max(r1, r2))
      throw std::invalid_argument("exact mass properties: one sphere lies inside the other (centres " +
                                  std::to_string(distance) + " m apart, radii " + std::to_string(r1) + " and " +
                                  std::to_string(r2) + " m)");
    axis = separation / distance;
    const double plane = (distance * distance + r1 * r1 - r2 * r2) / (2.0 * distance);
    pieces.push_back({0.0, sphere_slab(r1, -r1, std::min(plane, r1))});
    pieces.push_back({distance, sphere_slab(r2, std::max(plane - distance, -r2), r2)});
  }

  double volume = 0.0;
  double axial_moment = 0.0;
  double radial_second = 0.0;
  for (const AxialPiece& piece : pieces) {
    volume += piece.slab.volume;
    axial_moment += piece.centre_offset * piece.slab.volume + piece.slab.axial_first;
    radial_second += piece.slab.radial_second;
  }
  const double com_offset = axial_moment / volume;
  double axial_spread = 0.0;  // integral of (s - s_com)^2 dV, s along the axis
  for (const AxialPiece& piece : pieces) {
    const double shift = piece.centre_offset - com_offset;
    axial_spread += piece.slab.axial_second + 2.0 * shift * piece.slab.axial_first + shift * shift * piece.slab.volume;
  }

  MassProperties properties;
  properties.volume = volume;
  properties.mass = density * volume;
  properties.centre_of_mass = origin + com_offset * axis;
  // About the axis: rho int rho^2 dV; about any perpendicular axis through the COM:
  // rho int (rho^2 / 2 + (s - s_com)^2) dV, since y^2 and z^2 each average half of rho^2.
  const double axial_inertia = density * radial_second;
  const double transverse_inertia = density * (0.5 * radial_second + axial_spread);
  const Eigen::Matrix3d along_axis = axis * axis.transpose();
  properties.inertia =
      transverse_inertia * (Eigen::Matrix3d::Identity() - along_axis) + axial_inertia * along_axis;
  set_principal_frame(properties);
  return properties;
}

void set_principal_frame(MassProperties& properties) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(properties.inertia);
  if (solver.info() != Eigen::Success) throw std::runtime_error("inertia tensor: eigen decomposition failed");
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d eigenvectors = solver.eigenvectors();
  const double tolerance = kDegenerateMomentTolerance * moments.cwiseAbs().maxCoeff();
  const bool low_pair_equal = moments[1] - moments[0] <= tolerance;
  const bool high_pair_equal = moments[2] - moments[1] <= tolerance;

  Eigen::Matrix3d axes;
  if (low_pair_equal && high_pair_equal) {
    axes.setIdentity();  // a sphere: every frame is principal; keep the template's
  } else if (low_pair_equal || high_pair_equal) {
    // Two equal moments (a pair, any axisymmetric clump): the distinct axis is unique up to its
    // sign; in the degenerate plane take the template axis least aligned with it, projected.
    const int distinct = low_pair_equal ? 2 : 0;
    const Eigen::Vector3d unique_axis = with_canonical_sign(eigenvectors.col(distinct));
    Eigen::Index least_aligned = 0;
    unique_axis.cwiseAbs().minCoeff(&least_aligned);
    const Eigen::Vector3d template_axis = Eigen::Matrix3d::Identity().col(least_aligned);
    const Eigen::Vector3d in_plane = (template_axis - template_axis.dot(unique_axis) * unique_axis).normalized();
    const Eigen::Vector3d other_in_plane = unique_axis.cross(in_plane);
    if (distinct == 0)
      axes << unique_axis, in_plane, other_in_plane;  // (u, v, u x v)
    else
      axes << in_plane, other_in_plane, unique_axis;  // (v, u x v, u): v x (u x v) = u
  } else {
    const Eigen::Vector3d first = with_canonical_sign(eigenvectors.col(0));
    const Eigen::Vector3d second = with_canonical_sign(eigenvectors.col(1));
    axes << first, second, first.cross(second);  // det = +1 by construction
  }
  properties.principal_moments = moments;
  properties.principal_axes = axes;
}

}  // namespace shearbox::clump
