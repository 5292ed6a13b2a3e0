// The direct shear apparatus as walls: the paper's Fig. 2 with flanges.
//
//  side view (x right, z up), lower box shifted by s to the right:
//
//        |  upper box (fixed)   |
//        |       plate  v P     |
//        |======================|   <- plate (floating, one vertical degree of freedom)
//        |                      |
//        |                      |________  <- upper flange (fixed), z = +gap/2
//  ______|_     shear plane z=0  ________|   gap between the halves
//  lower flange |                      |   z = -gap/2; the lower flange moves with the lower box
//     (moves)   |  lower box (moves +x)|
//               |______________________|   <- bottom
//
// The upper side walls reach half an upper height above the top of the upper box, so the plate
// can rise (dilation) without opening the box, or up to the plate's start when that is higher (the
// top of a pour column: the walls then hold the falling particles; they are kinematic, and above
// the plate nothing touches them once it is lowered onto the packing). A flange is as wide as the
// shear displacement plus a particle, so the halves never leave a hole where they offset.
#pragma once

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

struct ShearBoxWalls {
  int upper_x_minus = -1, upper_x_plus = -1, upper_y_minus = -1, upper_y_plus = -1;
  int plate = -1;
  int upper_flange = -1;
  int lower_x_minus = -1, lower_x_plus = -1, lower_y_minus = -1, lower_y_plus = -1;
  int bottom = -1;
  int lower_flange = -1;

  // The walls that move with the lower box.
  std::vector<int> lower_box() const {
    return {lower_x_minus, lower_x_plus, lower_y_minus, lower_y_plus, bottom, lower_flange};
  }
  // The walls of the upper box whose x-forces make F_S (Eq. 14, and the flange).
  std::vector<int> upper_box() const {
    return {upper_x_minus, upper_x_plus, upper_y_minus, upper_y_plus, plate, upper_flange};
  }
};

// Heights of the box, m, in the frame of shear_box.h (origin at the centre of the shear plane).
struct ShearBoxLevels {
  double top;     // gap/2 + upper_height, the top of the upper box
  double bottom;  // -(gap/2 + lower_height), the bottom of the lower box
};
ShearBoxLevels shear_box_levels(const scene::ShearBox& box);

// The top of the space the particles are inserted in, where the plate starts, m: for packing
// "growth" the top of the upper box plus growth.headroom upper heights; for "pour" the column's,
// bottom + height_factor (top - bottom).
double fill_top(const scene::ShearBox& box, const scene::Protocol& protocol);

// Appends the panels to world.walls and returns their indices. `flange_width` and `plate_start`
// (the plate's height, at least the top of the upper box) in m.
ShearBoxWalls add_shear_box_walls(const scene::ShearBox& box, int side_material, int cover_material,
                                  double flange_width, double plate_start, WorldDefinition& world);

}  // namespace shearbox::protocol
