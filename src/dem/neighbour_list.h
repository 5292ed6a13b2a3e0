// Verlet neighbour lists built on a cell grid: every pair of spheres of different bodies closer
// than r_a + r_b + skin, and every sphere-wall pair closer than r + skin. A list stays valid
// until two spheres together may have closed the skin (the two largest moves since the build,
// plus twice the growth of the radii, reach the skin: LAMMPS' half-skin test, on the two largest
// moves instead of twice the largest) or a sphere and a wall together have moved a skin.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dem/dem_model.h"

namespace shearbox::dem {

// A sphere as the search reads it, stored in cell order: a cell's neighbours are read from
// contiguous memory, not from wherever the layout put their spheres.
struct CellSphere {
  Eigen::Vector3d position;  // m
  double radius;             // m
};

// A uniform grid over the spheres' bounding box with cells no smaller than the largest
// interaction distance, so that every neighbour of a sphere lies in its cell or the 26 around.
// Spheres are counting-sorted by cell (cell_start is CSR over cells), ascending within a cell.
struct CellGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double cell_size = 0.0;
  std::int64_t dims[3] = {1, 1, 1};
  std::vector<std::int32_t> cell_start;
  std::vector<std::int32_t> sorted_spheres;
  std::vector<CellSphere> sorted_geometry;  // [sphere_count], of sorted_spheres[k] at k

  std::int64_t coordinate(const Eigen::Vector3d& x, int axis) const;
  std::int64_t cell_of(const Eigen::Vector3d& x) const;
};

// A slot of the last build in contact, with its spring: the springs outlive a rebuild.
struct ContactInForce {
  ContactSlot slot;
  Eigen::Vector3d spring;  // m
};

// What one build hands from part to part; empty between builds.
struct NeighbourBuild {
  CellGrid grid;
  std::vector<ContactInForce> touching_pairs;  // the last build's slots in contact
  std::vector<ContactInForce> touching_walls;  // the last build's wall slots in contact
  std::size_t last_pair_count = 0;
  std::size_t last_wall_count = 0;
  std::vector<std::int32_t> row_count;                 // [sphere_count + 1]: candidates of sphere a at a + 1
  std::vector<std::vector<std::int32_t>> thread_rows;  // [team]: each thread's rows, in sphere order
  std::vector<std::int32_t> wall_row_count;            // [sphere_count + 1]: wall candidates of sphere s at s + 1
  std::vector<std::vector<ContactSlot>> thread_wall_rows;  // [team]: each thread's wall slots, in sphere order
  std::vector<std::int64_t> thread_first;              // [team]: the first sphere of each thread's rows, or -1
  std::vector<ContactSlot> wall_contacts;              // the finish's wall slots, joined from the threads' rows
};

// Rebuilds data.pairs, data.wall_contacts and the per-sphere CSR from data.sphere_position,
// carrying the tangential springs of the contacts that stay in the list. In three parts, so that
// a step's team shares the search of pair and wall candidates, the build's dearest part (90 % of
// it on a falling column of 2e5 spheres): begin by one thread (an `omp single`); search by every
// thread of the team (an `omp for`); finish by every thread too, which joins the rows and counts
// the CSR in `omp single`s and shares out the carried springs' records (by block) and the CSR
// rows' sorts (by sphere). The lists are the same for any team (DemEngine::rebuild_neighbour_lists).
// First: the last lists' contacts in force (slots and springs) into `build`, the lists released;
// then, if the bodies are laid out afresh, their spheres renumbered (new_sphere_of: old slot ->
// new, spatial_order.h); then the build's three parts.
void keep_contacts_in_force(DemData& data, NeighbourBuild& build);
void renumber_contacts_in_force(const std::vector<std::int32_t>& new_sphere_of, NeighbourBuild& build);
void begin_neighbour_build(const DemModel& model, DemData& data, NeighbourBuild& build, int team);
void search_neighbour_candidates(const DemModel& model, const DemData& data, NeighbourBuild& build);
void finish_neighbour_build(const DemModel& model, DemData& data, NeighbourBuild& build);

// Called by one thread before each step: true when the lists are to be rebuilt now, at
// data.skin. Given the largest and the second largest distance a sphere has moved since the
// build (DemEngine tracks them while placing spheres), a gap of the build may have closed by the
// two largest moves plus twice the growth of the radii, or by the largest move, its growth and a
// wall's move. The lists have expired when that closing reaches the skin.
//
// With model.adaptive_skin (numerics.dem.adaptive_skin) it also sets the skin. A list of skin s
// costs each step, a sphere, a distance test for each of its e(s) ~ c s candidates out of
// contact, and a rebuild every T(s) = s / u steps (u: how fast the gaps close, m a step), kappa
// distance tests a sphere (kRebuildCostInDistanceTests); so c s + kappa u / s tests a step,
// least at s* = sqrt(kappa u / c) = sqrt(kappa u s / e), where one rebuild costs what the list's
// extra tests cost over its life (e T = kappa). An expired list is rebuilt at s* (measured on the
// list now: e, u = closing / steps since the build), bounded to half and twice the skin of the
// list and to [skin_min, skin_max]. A list that has not expired is rebuilt at s* once its extra
// tests have cost one rebuild and s* is at most half its skin (a still bed sheds the candidates
// of a skin made for the flow that formed it). The skin changes the candidates, not the forces
// nor their order (DemNeighbourList.ForcesDoNotDependOnTheSkin): a run's results do not depend on
// it; its speed and memory do.
bool neighbour_rebuild_due(const DemModel& model, DemData& data, double largest_move, double second_largest_move);
// kappa: a rebuild's cost a sphere, in distance tests of a candidate out of contact. It sets the
// speed only, never a result. Chosen by measuring whole runs on this project's 2-core machine
// (results/bench/adaptive_skin_2026-12-24.md): Table 1 (1986 spheres) and the falling column of
// 2e5 spheres at kappa 50, 100, 200 and 400; 200 was the fastest or within noise of it on both
// (a rebuild lays the bodies out, sorts, searches and carries: far dearer than the 320 ns a
// sphere of its search alone suggest).
inline constexpr double kRebuildCostInDistanceTests = 200.0;

// Reference for tests: all (a, b) sphere pairs within r_a + r_b + skin, by testing every pair.
std::vector<std::pair<int, int>> brute_force_pairs(const DemModel& model, const DemData& data);

}  // namespace shearbox::dem
