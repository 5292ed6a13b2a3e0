// Where a candidate contact touches: its normal, overlap and contact point from the spheres'
// positions and sizes. The force loop and everything that shows a contact (its overlap, the
// faults, the state blob, the elastic energy) call the same functions, so what they derive is
// bit for bit what the force loop used: the contacts store no overlap of their own.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/dem_model.h"
#include "dem/wall_geometry.h"

namespace shearbox::dem {

struct ContactGeometry {
  Eigen::Vector3d normal;  // unit, from side a to side b (a wall contact: from the wall to the sphere)
  double overlap;          // m, > 0
  double smaller_radius;   // m (a wall contact: the sphere's radius)
  double effective_radius; // R* = r_a r_b / (r_a + r_b), m (a wall contact: the sphere's radius)
  Eigen::Vector3d point;   // m, space frame: mid-way through the overlap
  double overlap_ratio() const { return overlap / smaller_radius; }
};

// False, and `geometry` untouched, when spheres a and b, at `sphere_position` (the data's, or as
// place_spheres puts them), do not overlap. Hot (the pair loop): the test for a candidate out of
// contact is one squared distance.
[[gnu::always_inline]] inline bool pair_contact_geometry(const DemModel& model, const DemData& data,
                                                         const std::vector<Eigen::Vector3d>& sphere_position,
                                                         std::int32_t a, std::int32_t b, ContactGeometry& geometry) {
  const Eigen::Vector3d between = sphere_position[b] - sphere_position[a];
  const double radius_a = sphere_radius_now(model, data, a);
  const double radius_b = sphere_radius_now(model, data, b);
  const double reach = radius_a + radius_b;
  const double distance_squared = between.squaredNorm();
  if (distance_squared >= reach * reach) return false;
  const double distance = std::sqrt(distance_squared);
  geometry.normal = between / distance;
  geometry.overlap = reach - distance;
  geometry.smaller_radius = std::min(radius_a, radius_b);
  geometry.effective_radius = radius_a * radius_b / reach;
  geometry.point = sphere_position[a] + (radius_a - 0.5 * geometry.overlap) * geometry.normal;
  return true;
}

// The same for a sphere and a wall; false when they do not overlap.
[[gnu::always_inline]] inline bool wall_contact_geometry(const DemModel& model, const DemData& data,
                                                         const std::vector<Eigen::Vector3d>& sphere_position,
                                                         std::int32_t wall, std::int32_t sphere,
                                                         ContactGeometry& geometry) {
  const double radius = sphere_radius_now(model, data, sphere);
  WallProximity proximity;
  if (!wall_proximity(model.wall_geometry[wall], sphere_position[sphere] - data.wall_point[wall], radius, proximity))
    return false;
  geometry.normal = proximity.normal;
  geometry.overlap = radius - proximity.distance;
  geometry.smaller_radius = radius;
  geometry.effective_radius = radius;
  geometry.point = sphere_position[sphere] - (radius - 0.5 * geometry.overlap) * geometry.normal;
  return true;
}

}  // namespace shearbox::dem
