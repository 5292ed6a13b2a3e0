#include "protocol/shear_box.h"

#include <algorithm>

namespace shearbox::protocol {
namespace {

int add_panel(WorldDefinition& world, const std::string& name, int material, const Eigen::Vector3d& centre,
              const Eigen::Vector3d& normal, const Eigen::Vector3d& axis_u, double half_u, double half_v) {
  WallDefinition wall;
  wall.name = name;
  wall.shape = WallShape::panel;
  wall.material = material;
  wall.point = centre;
  wall.normal = normal;
  wall.axis_u = axis_u;
  wall.half_length_u = half_u;
  wall.half_length_v = half_v;
  world.walls.push_back(wall);
  return static_cast<int>(world.walls.size()) - 1;
}

}  // namespace

ShearBoxLevels shear_box_levels(const scene::ShearBox& box) {
  return {0.5 * box.gap + box.upper_height, -(0.5 * box.gap + box.lower_height)};
}

double fill_top(const scene::ShearBox& box, const scene::Protocol& protocol) {
  const ShearBoxLevels levels = shear_box_levels(box);
  if (protocol.packing == scene::PackingMethod::growth) return levels.top + protocol.growth.headroom * box.upper_height;
  return levels.bottom + protocol.pour.height_factor * (levels.top - levels.bottom);
}

ShearBoxWalls add_shear_box_walls(const scene::ShearBox& box, int side_material, int cover_material,
                                  double flange_width, double plate_start, WorldDefinition& world) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const double half_length = 0.5 * box.length;
  const double half_width = 0.5 * box.width;
  const double half_gap = 0.5 * box.gap;
  // The upper walls rise half an upper height above the box's top, for dilation, or to the
  // plate's start when that is higher (a pour column).
  const double upper_wall_height = std::max(1.5 * box.upper_height, plate_start - half_gap);
  const double upper_centre = half_gap + 0.5 * upper_wall_height;
  const double lower_centre = -half_gap - 0.5 * box.lower_height;
  const double half_upper = 0.5 * upper_wall_height;
  const double half_lower = 0.5 * box.lower_height;
  const ShearBoxLevels levels = shear_box_levels(box);

  ShearBoxWalls walls;
  walls.upper_x_minus = add_panel(world, "upper_x_minus", side_material, {-half_length, 0, upper_centre}, x, y, half_width, half_upper);
  walls.upper_x_plus = add_panel(world, "upper_x_plus", side_material, {half_length, 0, upper_centre}, -x, y, half_width, half_upper);
  walls.upper_y_minus = add_panel(world, "upper_y_minus", side_material, {0, -half_width, upper_centre}, y, x, half_length, half_upper);
  walls.upper_y_plus = add_panel(world, "upper_y_plus", side_material, {0, half_width, upper_centre}, -y, x, half_length, half_upper);
  walls.plate = add_panel(world, "plate", cover_material, {0, 0, plate_start}, -z, x, half_length, half_width);
  walls.upper_flange = add_panel(world, "upper_flange", side_material, {half_length + 0.5 * flange_width, 0, half_gap},
                                 -z, x, 0.5 * flange_width, half_width);
  walls.lower_x_minus = add_panel(world, "lower_x_minus", side_material, {-half_length, 0, lower_centre}, x, y, half_width, half_lower);
  walls.lower_x_plus = add_panel(world, "lower_x_plus", side_material, {half_length, 0, lower_centre}, -x, y, half_width, half_lower);
  walls.lower_y_minus = add_panel(world, "lower_y_minus", side_material, {0, -half_width, lower_centre}, y, x, half_length, half_lower);
  walls.lower_y_plus = add_panel(world, "lower_y_plus", side_material, {0, half_width, lower_centre}, -y, x, half_length, half_lower);
  walls.bottom = add_panel(world, "bottom", cover_material, {0, 0, levels.bottom}, z, x, half_length, half_width);
  walls.lower_flange = add_panel(world, "lower_flange", side_material, {-half_length - 0.5 * flange_width, 0, -half_gap},
                                 z, x, 0.5 * flange_width, half_width);
  return walls;
}

}  // namespace shearbox::protocol
