#include "dem/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace shearbox::dem {
namespace {

constexpr std::uint64_t kCellLimit = (1u << 21) - 1;  // 21 bits a coordinate: a 63-bit key

// The 21 low bits of x spread to every third bit (bit i -> bit 3i).
std::uint64_t spread_bits(std::uint64_t x) {
  x &= kCellLimit;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The cell coordinate of `offset` (m from the lowest corner), clamped to the key's range; a NaN
// goes to cell 0 (the step reports it as a fault).
std::uint64_t cell_coordinate(double offset, double cell_size) {
  const double c = offset / cell_size;
  if (!(c >= 0.0)) return 0;
  return c < static_cast<double>(kCellLimit) ? static_cast<std::uint64_t>(c) : kCellLimit;
}

}  // namespace

std::vector<std::int32_t> spatial_body_order(const DemModel& model, const DemData& data) {
  const auto body_count = static_cast<std::size_t>(model.body_count());
  auto first_sphere = [&](std::size_t b) -> const Eigen::Vector3d& {
    return data.sphere_position[static_cast<std::size_t>(model.body_first_sphere[b])];
  };
  Eigen::Vector3d low = first_sphere(0);
  for (std::size_t b = 1; b < body_count; ++b) low = low.cwiseMin(first_sphere(b));
  const double cell_size = 2.0 * (model.largest_sphere_radius * data.size_scale) + data.skin;
  struct Keyed {
    std::uint64_t key;  // Morton code of the cell
    std::int32_t id;    // input index: the tie-break that makes the order a function of positions
    std::int32_t slot;  // where the body is now
  };
  std::vector<Keyed> keyed(body_count);
  for (std::size_t b = 0; b < body_count; ++b) {
    const Eigen::Vector3d offset = first_sphere(b) - low;
    keyed[b] = {spread_bits(cell_coordinate(offset.x(), cell_size)) |
                    spread_bits(cell_coordinate(offset.y(), cell_size)) << 1 |
                    spread_bits(cell_coordinate(offset.z(), cell_size)) << 2,
                data.body_id[b], static_cast<std::int32_t>(b)};
  }
  std::sort(keyed.begin(), keyed.end(),
            [](const Keyed& l, const Keyed& r) { return l.key != r.key ? l.key < r.key : l.id < r.id; });
  bool unchanged = true;
  std::vector<std::int32_t> order(body_count);
  for (std::size_t b = 0; b < body_count; ++b) {
    order[b] = keyed[b].slot;
    unchanged = unchanged && keyed[b].slot == static_cast<std::int32_t>(b);
  }
  if (unchanged) order.clear();
  return order;
}

namespace {

// permute(array, order) for each array, each an OpenMP task (the caller waits for them).
template <class... Arrays>
void permute_as_tasks(const std::vector<std::int32_t>& order, Arrays&... arrays) {
  // The order is passed to the task's function, not captured: with `shared` on a lambda's
  // captured reference, the first rebuild never finished here (GCC 12.2).
  auto task = [](auto& values, const std::vector<std::int32_t>& permutation) {
#pragma omp task default(none) shared(values, permutation)
    permute(values, permutation);
  };
  (task(arrays, order), ...);
}

// The model's per-body and per-sphere arrays moved to `body_order` (new slot -> old slot), the
// spheres following their bodies, each body's in their own order. Returns that sphere order.
std::vector<std::int32_t> permute_model(const std::vector<std::int32_t>& body_order, DemModel& model) {
  const std::size_t body_count = body_order.size();
  std::vector<std::int32_t> sphere_order;
  sphere_order.reserve(model.sphere_radius.size());
  std::vector<std::int32_t> first_sphere(body_count);
  std::vector<std::int32_t> smallest_sphere(body_count);
  for (std::size_t b = 0; b < body_count; ++b) {
    const auto old = static_cast<std::size_t>(body_order[b]);
    first_sphere[b] = static_cast<std::int32_t>(sphere_order.size());
    smallest_sphere[b] = first_sphere[b] + (model.body_smallest_sphere[old] - model.body_first_sphere[old]);
    for (std::int32_t k = 0; k < model.body_sphere_count[old]; ++k)
      sphere_order.push_back(model.body_first_sphere[old] + k);
  }
  permute(model.body_mass, body_order);
  permute(model.body_inverse_mass, body_order);
  permute(model.body_inertia, body_order);
  permute(model.body_inverse_inertia, body_order);
  permute(model.body_sphere_count, body_order);
  model.body_first_sphere = std::move(first_sphere);
  model.body_smallest_sphere = std::move(smallest_sphere);
  for (std::size_t b = 0; b < body_count; ++b)
    for (std::int32_t k = 0; k < model.body_sphere_count[b]; ++k)
      model.sphere_body[static_cast<std::size_t>(model.body_first_sphere[b] + k)] = static_cast<std::int32_t>(b);
  permute(model.sphere_offset, sphere_order);
  permute(model.sphere_radius, sphere_order);
  permute(model.sphere_material, sphere_order);
  return sphere_order;
}

}  // namespace

std::vector<std::int32_t> apply_body_order(const std::vector<std::int32_t>& body_order, DemModel& laid_out,
                                           DemData& data) {
  const std::size_t body_count = body_order.size();
  const std::vector<std::int32_t> sphere_order = permute_model(body_order, laid_out);

  // The arrays are independent: each is a task, so that the team waiting at the end of the
  // rebuild's `omp single` moves them with this thread (outside a parallel region, this one
  // thread runs them all).
  permute_as_tasks(body_order, data.position, data.orientation, data.velocity, data.angular_velocity,
                   data.body_angular_velocity, data.rotation, data.force, data.torque, data.external_force);
  permute_as_tasks(sphere_order, data.sphere_position, data.sphere_position_at_build);
  permute(data.body_id, body_order);
  permute(data.sphere_id, sphere_order);
#pragma omp taskwait
  for (std::size_t b = 0; b < body_count; ++b) data.body_slot[static_cast<std::size_t>(data.body_id[b])] = static_cast<std::int32_t>(b);
  std::vector<std::int32_t> new_sphere_of(sphere_order.size());
  for (std::size_t s = 0; s < sphere_order.size(); ++s) {
    data.sphere_slot[static_cast<std::size_t>(data.sphere_id[s])] = static_cast<std::int32_t>(s);
    new_sphere_of[static_cast<std::size_t>(sphere_order[s])] = static_cast<std::int32_t>(s);
  }
  return new_sphere_of;
}

std::vector<std::int32_t> touching_pairs_in_input_order(const DemData& data) {
  std::vector<std::int32_t> touching;
  for (std::size_t p = 0; p < data.pairs.size(); ++p)
    if (pair_in_contact(data, static_cast<std::int64_t>(p))) touching.push_back(static_cast<std::int32_t>(p));
  auto key = [&](std::int32_t p) {
    return std::pair{data.sphere_id[data.pairs[p].a], data.sphere_id[data.pairs[p].b]};
  };
  std::sort(touching.begin(), touching.end(), [&](std::int32_t l, std::int32_t r) { return key(l) < key(r); });
  return touching;
}

DemModel input_order_model(const DemModel& laid_out, const DemData& data) {
  // Input body b sits in slot body_slot[b]; its spheres follow it in their own order, which is
  // the input order of the spheres (a body's spheres are contiguous in the input).
  DemModel model = laid_out;
  permute_model(data.body_slot, model);
  return model;
}

void set_input_order(const DemModel& model, DemData& data) {
  data.body_id.resize(static_cast<std::size_t>(model.body_count()));
  std::iota(data.body_id.begin(), data.body_id.end(), 0);
  data.body_slot = data.body_id;
  data.sphere_id.resize(static_cast<std::size_t>(model.sphere_count()));
  std::iota(data.sphere_id.begin(), data.sphere_id.end(), 0);
  data.sphere_slot = data.sphere_id;
}

}  // namespace shearbox::dem
