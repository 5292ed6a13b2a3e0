// Mass properties of a rigid union of spheres: mass, centre of mass, inertia tensor, principal
// moments and axes. Overlapping spheres are integrated as their union, never summed.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace shearbox::clump {

// Spheres of one clump in its template frame, in metres.
struct ClumpGeometry {
  std::vector<Eigen::Vector3d> centres;  // m
  std::vector<double> radii;             // m, > 0
};

struct MassProperties {
  double volume = 0.0;  // m^3
  double mass = 0.0;    // kg
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // m, template frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the centre of mass, template frame
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // kg m^2, ascending
  // Columns are the principal (body) axes expressed in the template frame; a proper rotation
  // (det = +1): template vector = principal_axes * body vector.
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
};

// Eqs. 1-3 of the paper (as corrected in NOTES.md) on a grid of cubic voxels of edge h (m): a
// voxel belongs to the clump when its centre lies inside a sphere; each voxel counts its own
// inertia (h^2/6 per unit mass about each axis) besides the parallel-axis term.
MassProperties voxel_mass_properties(const ClumpGeometry& geometry, double density, double voxel_size);

// Closed forms: one sphere, or two spheres (any radii, overlapping or not) via the lens of two
// spherical caps. Throws std::invalid_argument for more than two spheres or one inside another.
MassProperties exact_mass_properties(const ClumpGeometry& geometry, double density);

// Diagonalises `inertia` (Eigen's SelfAdjointEigenSolver) and fills principal_moments/axes.
void set_principal_frame(MassProperties& properties);

}  // namespace shearbox::clump
