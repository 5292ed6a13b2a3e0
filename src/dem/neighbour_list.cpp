#include "dem/neighbour_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "dem/touching_rows.h"

namespace shearbox::dem {

std::int64_t CellGrid::coordinate(const Eigen::Vector3d& x, int axis) const {
  const auto c = static_cast<std::int64_t>(std::floor((x[axis] - origin[axis]) / cell_size));
  return std::clamp<std::int64_t>(c, 0, dims[axis] - 1);
}

std::int64_t CellGrid::cell_of(const Eigen::Vector3d& x) const {
  return (coordinate(x, 2) * dims[1] + coordinate(x, 1)) * dims[0] + coordinate(x, 0);
}

namespace {

CellGrid make_grid(const DemModel& model, const DemData& data, const std::vector<Eigen::Vector3d>& positions,
                   double cell_size) {
  CellGrid grid;
  Eigen::Vector3d low = positions[0];
  Eigen::Vector3d high = positions[0];
  for (const auto& x : positions) {
    low = low.cwiseMin(x);
    high = high.cwiseMax(x);
  }
  // Never more cells than about 8 per sphere: a few escaped spheres must not blow up memory.
  const double max_cells = 8.0 * static_cast<double>(positions.size()) + 27.0;
  grid.cell_size = cell_size;
  for (;;) {
    double cells = 1.0;
    for (int axis = 0; axis < 3; ++axis) cells *= std::floor((high[axis] - low[axis]) / grid.cell_size) + 1.0;
    if (cells <= max_cells) break;
    grid.cell_size *= 2.0;
  }
  grid.origin = low;
  for (int axis = 0; axis < 3; ++axis)
    grid.dims[axis] = static_cast<std::int64_t>(std::floor((high[axis] - low[axis]) / grid.cell_size)) + 1;
  const std::int64_t cell_count = grid.dims[0] * grid.dims[1] * grid.dims[2];
  grid.cell_start.assign(static_cast<std::size_t>(cell_count + 1), 0);
  std::vector<std::int64_t> cell_of_sphere(positions.size());
  for (std::size_t s = 0; s < positions.size(); ++s) {
    cell_of_sphere[s] = grid.cell_of(positions[s]);
    ++grid.cell_start[static_cast<std::size_t>(cell_of_sphere[s] + 1)];
  }
  for (std::int64_t c = 0; c < cell_count; ++c)
    grid.cell_start[static_cast<std::size_t>(c + 1)] += grid.cell_start[static_cast<std::size_t>(c)];
  std::vector<std::int32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  grid.sorted_spheres.resize(positions.size());
  grid.sorted_geometry.resize(positions.size());
  for (std::size_t s = 0; s < positions.size(); ++s) {
    const auto k = static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of_sphere[s])]++);
    grid.sorted_spheres[k] = static_cast<std::int32_t>(s);
    grid.sorted_geometry[k] = {positions[s], sphere_radius_now(model, data, static_cast<std::int64_t>(s))};
  }
  return grid;
}

// The slots of `slots` for which `in_contact(i)`, with their springs, `spring(i)`: counted first
// and held at their exact count (a rebuild's peak memory is when these and the last lists are
// both held; growing by doubling took up to twice as much).
template <class InContact, class Spring>
std::vector<ContactInForce> contacts_in_force(const std::vector<ContactSlot>& slots, InContact in_contact,
                                              Spring spring) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) count += in_contact(i) ? 1 : 0;
  std::vector<ContactInForce> touching;
  touching.reserve(count);
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (in_contact(i)) touching.push_back({slots[i], spring(i)});
  return touching;
}

// Gives a vector's memory back (clear() keeps the capacity).
template <class T>
void release(std::vector<T>& values) {
  std::vector<T>().swap(values);
}

// The pair slots of `data.pairs` that were in contact get a record with their spring (the force
// loop writes its outputs before anything reads them); by every thread of the team. A contact in
// force is found in the row of its lower sphere: `build.row_count` now gives each sphere's run
// of slots, whose other spheres rise (the search's rows), so the contacts need no sort by slot
// (which took a fifth of a rebuild of the dense 2e4 lattice, and 0.1 s of the 2e5 lattice's,
// results/bench/team_shares_2026-12-24.md). Each slot found first holds its contact's index in
// `pair_record`; then each block takes its records in slot order, as a sort gave them (taken in
// the contacts' order, a block's records lost the order of its slots and the dense 2e5
// lattice's steps cost 13 % more), by the one thread that holds the block.
void carry_pair_springs(bool friction, DemData& data, const NeighbourBuild& build) {
  const std::vector<ContactInForce>& in_contact = build.touching_pairs;
  const std::vector<std::int32_t>& row_start = build.row_count;
  auto higher_sphere = [](const ContactSlot& slot) { return std::max(slot.a, slot.b); };
  const auto contact_count = static_cast<std::int64_t>(in_contact.size());
#pragma omp for schedule(static)
  for (std::int64_t c = 0; c < contact_count; ++c) {
    const ContactSlot& slot = in_contact[static_cast<std::size_t>(c)].slot;
    const auto low = static_cast<std::size_t>(std::min(slot.a, slot.b));
    const std::int32_t high = higher_sphere(slot);
    const auto row_begin = data.pairs.begin() + row_start[low];
    const auto row_end = data.pairs.begin() + row_start[low + 1];
    const auto at = std::partition_point(row_begin, row_end, [&](const ContactSlot& s) { return higher_sphere(s) < high; });
    // Not a candidate now: it would have moved more than the skin in one step since it touched.
    if (at == row_end || higher_sphere(*at) != high) continue;
    data.pair_record[static_cast<std::size_t>(at - data.pairs.begin())] = static_cast<std::int32_t>(c);
  }
  const auto pair_count = static_cast<std::int64_t>(data.pairs.size());
  const auto block_count = static_cast<std::int64_t>(data.pair_blocks.size());
#pragma omp for schedule(static)
  for (std::int64_t block = 0; block < block_count; ++block)
    for (std::int64_t p = block * kRecordBlockSlots; p < std::min(pair_count, (block + 1) * kRecordBlockSlots); ++p) {
      const std::int32_t contact = data.pair_record[static_cast<std::size_t>(p)];
      if (contact == kNoRecord) continue;
      open_pair_record(data, p, friction);
      if (friction)
        data.pair_springs[static_cast<std::size_t>(data.pair_record[static_cast<std::size_t>(p)])] =
            in_contact[static_cast<std::size_t>(contact)].spring;
    }
}

// The same for the wall slots, whose arrays have an element a slot: sets `touching` and, with
// friction, `springs` (without friction there is no tangential history and `springs` is left
// empty). The last build's slots in contact (their spheres already renumbered to the current
// layout) and the current slots are both taken in (sphere, wall) order, the current slots' own.
void carry_wall_springs(std::vector<ContactInForce> in_contact, const std::vector<ContactSlot>& current, bool friction,
                        std::vector<Eigen::Vector3d>& springs, std::vector<std::uint8_t>& touching) {
  auto key = [](const ContactSlot& s) { return std::pair{s.b, s.a}; };
  std::sort(in_contact.begin(), in_contact.end(),
            [&](const ContactInForce& l, const ContactInForce& r) { return key(l.slot) < key(r.slot); });
  if (friction)
    springs.assign(current.size(), Eigen::Vector3d::Zero());
  else
    release(springs);
  touching.assign(current.size(), 0);
  std::size_t c = 0;
  for (std::size_t i = 0; i < current.size(); ++i) {
    while (c < in_contact.size() && key(in_contact[c].slot) < key(current[i])) ++c;
    if (c == in_contact.size() || key(in_contact[c].slot) != key(current[i])) continue;
    if (friction) springs[i] = in_contact[c].spring;
    touching[i] = 1;
  }
}

}  // namespace

void keep_contacts_in_force(DemData& data, NeighbourBuild& build) {
  // A rebuild holds one list at a time: the springs in force are kept, then the last build's
  // slots are released before the layout and the new lists are made (a run's peak memory is a
  // rebuild's; issue 17's target is bytes per sphere). What the slots output (force and point,
  // two thirds of a record) and the CSR are not kept, so they go first, before the copy.
  data.pair_outputs = {};
  release(data.sphere_pair_entries);
  release(data.sphere_pair_touching);
  release(data.wall_contact_force);
  release(data.wall_contact_point);
  build.last_pair_count = data.pairs.size();
  build.touching_pairs = contacts_in_force(
      data.pairs, [&](std::size_t p) { return pair_in_contact(data, static_cast<std::int64_t>(p)); },
      [&](std::size_t p) { return pair_spring(data, static_cast<std::int64_t>(p)); });
  release(data.pairs);
  release(data.pair_record);
  release(data.pair_blocks);
  data.pair_springs = {};
  build.last_wall_count = data.wall_contacts.size();
  build.touching_walls = contacts_in_force(
      data.wall_contacts, [&](std::size_t c) { return data.wall_contact_touching[c] != 0; },
      [&](std::size_t c) {
        return data.wall_contact_spring.empty() ? Eigen::Vector3d::Zero() : data.wall_contact_spring[c];
      });
  release(data.wall_contacts);
  release(data.wall_contact_spring);
  release(data.wall_contact_touching);
}

void renumber_contacts_in_force(const std::vector<std::int32_t>& new_sphere_of, NeighbourBuild& build) {
  for (ContactInForce& contact : build.touching_pairs) {
    contact.slot.a = new_sphere_of[static_cast<std::size_t>(contact.slot.a)];
    contact.slot.b = new_sphere_of[static_cast<std::size_t>(contact.slot.b)];
  }
  for (ContactInForce& contact : build.touching_walls)
    contact.slot.b = new_sphere_of[static_cast<std::size_t>(contact.slot.b)];
}

void begin_neighbour_build(const DemModel& model, DemData& data, NeighbourBuild& build, int team) {
  const auto sphere_count = static_cast<std::size_t>(model.sphere_count());
  const double largest_radius = model.largest_sphere_radius * data.size_scale;
  build.grid = make_grid(model, data, data.sphere_position, 2.0 * largest_radius + data.skin);
  build.row_count.assign(sphere_count + 1, 0);
  build.wall_row_count.assign(sphere_count + 1, 0);
  build.thread_rows.assign(static_cast<std::size_t>(team), {});
  build.thread_wall_rows.assign(static_cast<std::size_t>(team), {});
  build.thread_first.assign(static_cast<std::size_t>(team), -1);
}

// The candidates of each sphere a (the spheres b > a in reach, ascending) as rows of 4-byte
// indices, each thread's share of the spheres in its own vector, so that the 8-byte slots are
// then allocated at their exact count; and its wall candidates (ascending walls) as slots.
void search_neighbour_candidates(const DemModel& model, const DemData& data, NeighbourBuild& build) {
  const auto sphere_count = static_cast<std::int64_t>(model.sphere_count());
  const auto wall_count = static_cast<std::size_t>(model.wall_count());
  const CellGrid& grid = build.grid;
  const auto thread = static_cast<std::size_t>(omp_get_thread_num());
  std::vector<std::int32_t>& others = build.thread_rows[thread];
  others.reserve(build.last_pair_count / build.thread_rows.size() + build.last_pair_count / 8 + 64);
  std::vector<ContactSlot>& wall_slots = build.thread_wall_rows[thread];
  wall_slots.reserve(build.last_wall_count / build.thread_wall_rows.size() + build.last_wall_count / 8 + 16);
#pragma omp for schedule(static)
  for (std::int64_t sphere = 0; sphere < sphere_count; ++sphere) {
    const auto a = static_cast<std::size_t>(sphere);
    if (build.thread_first[thread] < 0) build.thread_first[thread] = sphere;
    const Eigen::Vector3d& xa = data.sphere_position[a];
    const double radius_a = sphere_radius_now(model, data, sphere);
    const std::int32_t body_a = model.sphere_body[a];
    const std::int64_t cx = grid.coordinate(xa, 0), cy = grid.coordinate(xa, 1), cz = grid.coordinate(xa, 2);
    const auto row = static_cast<std::ptrdiff_t>(others.size());
    // The three cells of a row along x are adjacent in the grid's order, so each of the nine rows
    // around the sphere is one run of the cell-ordered spheres. The distance first, from the
    // cell-ordered copy; the body test only for a sphere in reach.
    const std::int64_t x_low = std::max<std::int64_t>(cx - 1, 0), x_high = std::min(cx + 1, grid.dims[0] - 1);
    for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); z <= std::min(cz + 1, grid.dims[2] - 1); ++z)
      for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, grid.dims[1] - 1); ++y) {
        const auto row_cells = static_cast<std::size_t>((z * grid.dims[1] + y) * grid.dims[0]);
        const std::int32_t end = grid.cell_start[row_cells + static_cast<std::size_t>(x_high) + 1];
        for (std::int32_t k = grid.cell_start[row_cells + static_cast<std::size_t>(x_low)]; k < end; ++k) {
          const auto b = static_cast<std::size_t>(grid.sorted_spheres[static_cast<std::size_t>(k)]);
          if (b <= a) continue;
          const CellSphere& other = grid.sorted_geometry[static_cast<std::size_t>(k)];
          const double reach = radius_a + other.radius + data.skin;
          if ((other.position - xa).squaredNorm() < reach * reach && model.sphere_body[b] != body_a)
            others.push_back(static_cast<std::int32_t>(b));
        }
      }
    std::sort(others.begin() + row, others.end());
    build.row_count[a + 1] = static_cast<std::int32_t>(others.size() - static_cast<std::size_t>(row));
    const std::size_t wall_row = wall_slots.size();
    for (std::size_t w = 0; w < wall_count; ++w)
      if (wall_candidate(model.wall_geometry[w], xa - data.wall_point[w], radius_a + data.skin))
        wall_slots.push_back({static_cast<std::int32_t>(w), static_cast<std::int32_t>(sphere)});
    build.wall_row_count[a + 1] = static_cast<std::int32_t>(wall_slots.size() - wall_row);
  }
}

namespace {

// The finish's first part, by one thread: the threads' rows joined into the pair and wall slots
// (`build.row_count` becomes each sphere's first slot), the grid released first, and the
// records reset.
void join_candidate_rows(const DemModel& model, DemData& data, NeighbourBuild& build) {
  const auto sphere_count = static_cast<std::size_t>(model.sphere_count());
  build.grid = CellGrid{};
  // The threads' rows in sphere order (a static schedule gives each thread one run of spheres).
  std::vector<std::int32_t>& row_start = build.row_count;
  for (std::size_t a = 0; a < sphere_count; ++a) row_start[a + 1] += row_start[a];
  std::vector<std::int32_t> others(static_cast<std::size_t>(row_start[sphere_count]));
  for (std::size_t t = 0; t < build.thread_rows.size(); ++t)
    if (build.thread_first[t] >= 0)
      std::copy(build.thread_rows[t].begin(), build.thread_rows[t].end(),
                others.begin() + row_start[static_cast<std::size_t>(build.thread_first[t])]);
  release(build.thread_rows);
  // The same for the wall slots: sphere_wall_start is the CSR of the rows.
  data.sphere_wall_start = std::move(build.wall_row_count);
  for (std::size_t s = 0; s < sphere_count; ++s) data.sphere_wall_start[s + 1] += data.sphere_wall_start[s];
  build.wall_contacts.resize(static_cast<std::size_t>(data.sphere_wall_start[sphere_count]));
  for (std::size_t t = 0; t < build.thread_wall_rows.size(); ++t)
    if (build.thread_first[t] >= 0)
      std::copy(build.thread_wall_rows[t].begin(), build.thread_wall_rows[t].end(),
                build.wall_contacts.begin() + data.sphere_wall_start[static_cast<std::size_t>(build.thread_first[t])]);
  release(build.thread_wall_rows);
  std::vector<ContactSlot> pairs;
  pairs.reserve(others.size());
  for (std::size_t a = 0; a < sphere_count; ++a) {
    const auto sphere = static_cast<std::int32_t>(a);
    for (std::int32_t k = row_start[a]; k < row_start[a + 1]; ++k) {
      const std::int32_t b = others[static_cast<std::size_t>(k)];
      pairs.push_back(data.sphere_id[a] < data.sphere_id[static_cast<std::size_t>(b)] ? ContactSlot{sphere, b}
                                                                                      : ContactSlot{b, sphere});
    }
  }
  release(others);
  data.pairs = std::move(pairs);
  reset_pair_records(data, model.features.friction);
}

// The third part, by one thread: the per-sphere CSR of the pair slots acting on it (its rows
// still unsorted), the carried contacts released.
void count_pair_rows(const DemModel& model, DemData& data, NeighbourBuild& build) {
  const auto sphere_count = static_cast<std::size_t>(model.sphere_count());
  release(build.touching_pairs);
  release(build.row_count);
  data.sphere_pair_start.assign(sphere_count + 1, 0);
  for (const auto& slot : data.pairs) {
    ++data.sphere_pair_start[static_cast<std::size_t>(slot.a) + 1];
    ++data.sphere_pair_start[static_cast<std::size_t>(slot.b) + 1];
  }
  for (std::size_t s = 0; s < sphere_count; ++s) data.sphere_pair_start[s + 1] += data.sphere_pair_start[s];
  data.sphere_pair_entries.resize(2 * data.pairs.size());
  std::vector<std::int32_t> fill(data.sphere_pair_start.begin(), data.sphere_pair_start.end() - 1);
  for (std::size_t p = 0; p < data.pairs.size(); ++p) {
    const auto index = static_cast<std::int32_t>(p);
    data.sphere_pair_entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(data.pairs[p].a)]++)] = ~index;
    data.sphere_pair_entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(data.pairs[p].b)]++)] = index;
  }
  data.sphere_pair_touching.assign(sphere_count, 0);
}

// The fourth, by the team: each row in input order of the other sphere (the order the input
// layout's slot order gave, so the sums are those of the input order), then its mask.
void sort_pair_rows(const DemModel& model, DemData& data) {
  auto other_id = [&](std::int32_t entry) {
    const ContactSlot& slot = data.pairs[static_cast<std::size_t>(entry >= 0 ? entry : ~entry)];
    return data.sphere_id[static_cast<std::size_t>(entry >= 0 ? slot.a : slot.b)];
  };
  const std::int64_t sphere_count = model.sphere_count();
#pragma omp for schedule(static)
  for (std::int64_t s = 0; s < sphere_count; ++s) {
    std::sort(data.sphere_pair_entries.begin() + data.sphere_pair_start[static_cast<std::size_t>(s)],
              data.sphere_pair_entries.begin() + data.sphere_pair_start[static_cast<std::size_t>(s) + 1],
              [&](std::int32_t l, std::int32_t r) { return other_id(l) < other_id(r); });
    mark_touching_row(data, static_cast<std::int32_t>(s));
  }
}

// The last, by one thread: the wall slots' springs, their sum order and outputs, and what the
// rebuild check compares with.
void finish_wall_slots(const DemModel& model, DemData& data, NeighbourBuild& build) {
  if (model.features.walls) {  // else no wall slot, and their arrays stay released
    carry_wall_springs(std::move(build.touching_walls), build.wall_contacts, model.features.friction,
                       data.wall_contact_spring, data.wall_contact_touching);
  }
  data.wall_contacts = std::move(build.wall_contacts);
  build = NeighbourBuild{};
  data.wall_sum_order.clear();
  for (const std::int32_t s : data.sphere_slot)
    for (std::int32_t c = data.sphere_wall_start[static_cast<std::size_t>(s)];
         c < data.sphere_wall_start[static_cast<std::size_t>(s) + 1]; ++c)
      data.wall_sum_order.push_back(c);
  data.wall_contact_force.assign(data.wall_contacts.size(), Eigen::Vector3d::Zero());
  data.wall_contact_point.assign(data.wall_contacts.size(), Eigen::Vector3d::Zero());
  data.sphere_position_at_build = data.sphere_position;
  data.wall_point_at_build = data.wall_point;
  data.largest_radius_at_build = model.largest_sphere_radius * data.size_scale;
  data.size_scale_at_build = data.size_scale;
  data.steps_at_build = data.steps;
  ++data.neighbour_builds;
}

}  // namespace

void finish_neighbour_build(const DemModel& model, DemData& data, NeighbourBuild& build) {
#pragma omp single
  join_candidate_rows(model, data, build);
  carry_pair_springs(model.features.friction, data, build);
#pragma omp single
  count_pair_rows(model, data, build);
  sort_pair_rows(model, data);
#pragma omp single
  finish_wall_slots(model, data, build);
}

namespace {

// How far a gap of the last build may have closed since (m): neighbour_rebuild_due.
double neighbour_closing(const DemModel& model, const DemData& data, double largest_move, double second_largest_move) {
  double wall_move = 0.0;
  for (std::size_t w = 0; w < data.wall_point.size(); ++w)
    wall_move = std::max(wall_move, (data.wall_point[w] - data.wall_point_at_build[w]).norm());
  // Sizes scale uniformly, so no radius grew by more than the largest one did.
  const double growth =
      std::max(0.0, model.largest_sphere_radius * data.size_scale - data.largest_radius_at_build);
  // A pair left out at the build was at least r_a + r_b + skin apart: it can touch only once
  // move_a + move_b plus both growths reach the skin, and move_a + move_b is at most the two
  // largest moves. A sphere left out for a wall: its move, its growth and the wall's.
  return std::max(largest_move + second_largest_move + 2.0 * growth, largest_move + growth + wall_move);
}

// The adaptive skin's part of neighbour_rebuild_due: s* and whether to rebuild at it.
bool adapt_skin(const DemModel& model, DemData& data, double closing, bool expired) {
  const auto steps = static_cast<double>(std::max<std::int64_t>(1, data.steps - data.steps_at_build));
  const double spheres = static_cast<double>(model.sphere_count());
  // e: the list's pair candidates out of contact a sphere (the last step's count of contacts).
  const double extra = static_cast<double>(static_cast<std::int64_t>(data.pairs.size()) - data.particle_contact_count) / spheres;
  // Not expired: rebuild only once the extra tests have cost a rebuild (e T >= kappa), and only
  // for a skin of at most half the present one.
  if (!expired && extra * steps < kRebuildCostInDistanceTests) return false;
  const double closing_speed = closing / steps;  // u, m a step
  const double balanced = std::sqrt(kRebuildCostInDistanceTests * closing_speed * data.skin / std::max(extra, 1e-3));
  const double skin = std::clamp(std::clamp(balanced, 0.5 * data.skin, 2.0 * data.skin), model.skin_min, model.skin_max);
  if (!expired && skin > 0.5 * data.skin) return false;
  data.skin = skin;
  return true;
}

}  // namespace

bool neighbour_rebuild_due(const DemModel& model, DemData& data, double largest_move, double second_largest_move) {
  const double closing = neighbour_closing(model, data, largest_move, second_largest_move);
  const bool expired = closing >= data.skin;
  return model.adaptive_skin ? adapt_skin(model, data, closing, expired) : expired;
}

std::vector<std::pair<int, int>> brute_force_pairs(const DemModel& model, const DemData& data) {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < static_cast<int>(model.sphere_count()); ++a)
    for (int b = a + 1; b < static_cast<int>(model.sphere_count()); ++b) {
      if (model.sphere_body[static_cast<std::size_t>(a)] == model.sphere_body[static_cast<std::size_t>(b)]) continue;
      const double reach = sphere_radius_now(model, data, a) + sphere_radius_now(model, data, b) + data.skin;
      if ((data.sphere_position[static_cast<std::size_t>(a)] - data.sphere_position[static_cast<std::size_t>(b)])
              .squaredNorm() < reach * reach)
        pairs.emplace_back(a, b);
    }
  return pairs;
}

}  // namespace shearbox::dem
