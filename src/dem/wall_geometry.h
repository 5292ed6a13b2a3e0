// Where a sphere touches a wall: infinite one-sided planes and finite rectangular panels.
//
//            axis_v = normal x axis_u
//              ^
//     +--------|--------+   a panel: the rectangle |u| <= half_length_u, |v| <= half_length_v
//     |        p ---> axis_u  around its centre p; a sphere whose centre projects inside it
//     +-----------------+   touches the face (normal = the panel's normal); one that projects
//                           outside touches the nearest rim point (normal from that point).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/engine.h"

namespace shearbox::dem {

struct WallGeometry {
  protocol::WallShape shape;
  Eigen::Vector3d normal;
  Eigen::Vector3d axis_u;
  Eigen::Vector3d axis_v;
  double half_length_u;
  double half_length_v;
};
// Hot: read for every sphere-wall candidate each step. 4 (+ 4 padding) + 3 x 24 + 2 x 8 bytes.
static_assert(sizeof(WallGeometry) == 96, "WallGeometry is hot: keep it at 96 bytes or restate its size");

struct WallProximity {
  double distance;         // m, from the sphere centre to the wall surface (< 0: centre behind)
  Eigen::Vector3d normal;  // unit, from the wall towards the sphere centre
};

// `centre` relative to the wall's current point. Returns false if the sphere cannot touch the
// wall within `reach` (m) of its centre, i.e. distance >= reach (or behind the panel's rim).
inline bool wall_proximity(const WallGeometry& wall, const Eigen::Vector3d& centre, double reach,
                           WallProximity& proximity) {
  const double height = centre.dot(wall.normal);
  if (wall.shape == protocol::WallShape::plane) {
    proximity = {height, wall.normal};
    return height < reach;
  }
  const double u = centre.dot(wall.axis_u);
  const double v = centre.dot(wall.axis_v);
  const double clamped_u = std::clamp(u, -wall.half_length_u, wall.half_length_u);
  const double clamped_v = std::clamp(v, -wall.half_length_v, wall.half_length_v);
  if (clamped_u == u && clamped_v == v) {
    proximity = {height, wall.normal};
    return height < reach && height > -reach;
  }
  if (height < 0.0) return false;  // behind the panel and beside it: no contact
  const Eigen::Vector3d from_rim = centre - clamped_u * wall.axis_u - clamped_v * wall.axis_v;
  const double distance = from_rim.norm();
  if (!(distance < reach) || distance == 0.0) return false;
  proximity = {distance, from_rim / distance};
  return true;
}

// The neighbour-list candidate test: true if the sphere centre is within `reach` (m) of the wall
// surface on either side, so that a move smaller than the skin cannot bring a sphere into
// contact unlisted. A panel's rectangle is reached from behind too: a sphere behind the plane
// and beside the rim touches nothing now (wall_proximity) but a small move over the rim puts it
// in contact with the face.
inline bool wall_candidate(const WallGeometry& wall, const Eigen::Vector3d& centre, double reach) {
  const double height = centre.dot(wall.normal);
  if (wall.shape == protocol::WallShape::plane) return height < reach;
  const double u = centre.dot(wall.axis_u);
  const double v = centre.dot(wall.axis_v);
  const double outside_u = u - std::clamp(u, -wall.half_length_u, wall.half_length_u);
  const double outside_v = v - std::clamp(v, -wall.half_length_v, wall.half_length_v);
  return height * height + outside_u * outside_u + outside_v * outside_v < reach * reach;
}

}  // namespace shearbox::dem
