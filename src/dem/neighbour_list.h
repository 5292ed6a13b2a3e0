// Verlet neighbour lists built on a cell grid: every pair of spheres of different bodies closer
// than r_a + r_b + skin, and every sphere-wall pair closer than r + skin. A list stays valid
// until two spheres together may have closed the skin (the two largest moves since the build,
// plus twice the growth of the radii, reach the skin: LAMMPS' half-skin test, on the two largest
// moves instead of twice the largest) or a sphere and a wall together have moved a skin.
#pragma once

#include <utility>
#include <vector>

#include "dem/dem_model.h"

namespace shearbox::dem {

// Rebuilds data.pairs, data.wall_contacts and the per-sphere CSR from data.sphere_position,
// carrying the tangential springs of the contacts that stay in the list.
void build_neighbour_lists(const DemModel& model, DemData& data);

// True when the lists built last may miss a contact now, given the largest and the second largest
// distance (m) a sphere has moved since the build (DemEngine tracks them while placing spheres).
bool neighbour_lists_expired(const DemModel& model, const DemData& data, double largest_move,
                             double second_largest_move);

// Reference for tests: all (a, b) sphere pairs within r_a + r_b + skin, by testing every pair.
std::vector<std::pair<int, int>> brute_force_pairs(const DemModel& model, const DemData& data);

}  // namespace shearbox::dem
