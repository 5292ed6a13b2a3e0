// The DEM engine's state blob (core/engine.h save_state / restore_state): every field of DemData
// that the next step reads, listed once (visit_state) for saving and for restoring. Derived data
// is not saved but recomputed alike: the time (steps x dt), R(q) of the clumps, the sphere
// positions, and the neighbour lists, built again from the positions and sizes of their last
// build so that the same contacts are candidates and the lists expire at the same step.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/state_fields.h"
#include "dem/dem_engine.h"
#include "dem/neighbour_list.h"

namespace shearbox::dem {
namespace {

using core::FieldLength;

// Version 1 of the "dem" state. A change of the field list is a new version: blobs of another
// are refused by StateReader.
constexpr std::int64_t kStateVersion = 1;

// The contacts in force, gathered from the slots in slot order (pairs by (a, b), wall contacts
// by (sphere, wall)); one element per contact.
struct ContactHistory {
  std::vector<std::int32_t> pair_spheres;         // [2 x pairs] a, b
  std::vector<Eigen::Vector3d> pair_spring;       // m, xi
  std::vector<double> pair_overlap_ratio;
  std::vector<Eigen::Vector3d> pair_force;        // N, on b
  std::vector<Eigen::Vector3d> pair_torque_a;     // N m
  std::vector<Eigen::Vector3d> pair_torque_b;     // N m
  std::vector<std::int32_t> wall_contact_ends;    // [2 x wall contacts] sphere, wall
  std::vector<Eigen::Vector3d> wall_contact_spring;  // m, xi
  std::vector<double> wall_contact_overlap_ratio;
  std::vector<Eigen::Vector3d> wall_contact_force;   // N, on the sphere
  std::vector<Eigen::Vector3d> wall_contact_torque;  // N m
};

// Every field of the state once, named as in the blob. `Data` and `Contacts` are const when
// saving. The per-body, per-sphere and per-wall fields have the lengths of this engine's world
// (body_angular_velocity: clumps only); the contacts any count.
template <class Data, class Contacts, class Visit>
void visit_state(Data& d, Contacts& c, Visit&& visit) {
  visit("steps", d.steps);
  visit("size_scale", d.size_scale);
  visit("position", d.position);
  visit("orientation", d.orientation);
  visit("velocity", d.velocity);
  visit("angular_velocity", d.angular_velocity);
  visit("body_angular_velocity", d.body_angular_velocity);
  visit("force", d.force);
  visit("torque", d.torque);
  visit("external_force", d.external_force);
  visit("wall_point", d.wall_point);
  visit("wall_velocity", d.wall_velocity);
  visit("wall_force", d.wall_force);
  visit("neighbour_builds", d.neighbour_builds);
  visit("size_scale_at_build", d.size_scale_at_build);
  visit("sphere_position_at_build", d.sphere_position_at_build);
  visit("wall_point_at_build", d.wall_point_at_build);
  visit("contact_count", d.contact_count);
  visit("particle_contact_count", d.particle_contact_count);
  visit("max_overlap_ratio", d.max_overlap_ratio);
  visit("pair_spheres", c.pair_spheres, FieldLength::any);
  visit("pair_spring", c.pair_spring, FieldLength::any);
  visit("pair_overlap_ratio", c.pair_overlap_ratio, FieldLength::any);
  visit("pair_force", c.pair_force, FieldLength::any);
  visit("pair_torque_a", c.pair_torque_a, FieldLength::any);
  visit("pair_torque_b", c.pair_torque_b, FieldLength::any);
  visit("wall_contact_ends", c.wall_contact_ends, FieldLength::any);
  visit("wall_contact_spring", c.wall_contact_spring, FieldLength::any);
  visit("wall_contact_overlap_ratio", c.wall_contact_overlap_ratio, FieldLength::any);
  visit("wall_contact_force", c.wall_contact_force, FieldLength::any);
  visit("wall_contact_torque", c.wall_contact_torque, FieldLength::any);
}

ContactHistory gather_contacts(const DemData& data) {
  ContactHistory c;
  for (std::size_t p = 0; p < data.pairs.size(); ++p) {
    const ContactSlot& slot = data.pairs[p];
    if (!slot.touching) continue;
    c.pair_spheres.insert(c.pair_spheres.end(), {slot.a, slot.b});
    c.pair_spring.push_back(slot.tangential_spring);
    c.pair_overlap_ratio.push_back(slot.overlap_ratio);
    c.pair_force.push_back(data.pair_force[p]);
    c.pair_torque_a.push_back(data.pair_torque_a[p]);
    c.pair_torque_b.push_back(data.pair_torque_b[p]);
  }
  for (std::size_t w = 0; w < data.wall_contacts.size(); ++w) {
    const ContactSlot& slot = data.wall_contacts[w];
    if (!slot.touching) continue;
    c.wall_contact_ends.insert(c.wall_contact_ends.end(), {slot.b, slot.a});
    c.wall_contact_spring.push_back(slot.tangential_spring);
    c.wall_contact_overlap_ratio.push_back(slot.overlap_ratio);
    c.wall_contact_force.push_back(data.wall_contact_force[w]);
    c.wall_contact_torque.push_back(data.wall_contact_torque[w]);
  }
  return c;
}

// The index of the slot keyed (first, second) in `slots`, sorted by `key`; throws if none.
template <class Key>
std::size_t slot_index(const std::vector<ContactSlot>& slots, std::pair<std::int32_t, std::int32_t> wanted, Key key) {
  const auto it = std::lower_bound(slots.begin(), slots.end(), wanted,
                                   [&](const ContactSlot& s, const auto& k) { return key(s) < k; });
  if (it == slots.end() || key(*it) != wanted)
    throw std::invalid_argument("engine state ('dem'): a contact in force (" + std::to_string(wanted.first) + ", " +
                                std::to_string(wanted.second) +
                                ") is not among the candidates of the lists' last build: the state is of another world");
  return static_cast<std::size_t>(it - slots.begin());
}

// Refuses contact fields of unequal lengths (before anything is restored).
void check_contact_lengths(const ContactHistory& c) {
  const std::size_t pairs = c.pair_spring.size();
  const std::size_t walls = c.wall_contact_spring.size();
  for (const std::size_t n : {c.pair_overlap_ratio.size(), c.pair_force.size(), c.pair_torque_a.size(),
                              c.pair_torque_b.size()})
    if (n != pairs || c.pair_spheres.size() != 2 * pairs)
      throw std::invalid_argument("engine state ('dem'): the pair contact fields have different lengths");
  for (const std::size_t n : {c.wall_contact_overlap_ratio.size(), c.wall_contact_force.size(),
                              c.wall_contact_torque.size()})
    if (n != walls || c.wall_contact_ends.size() != 2 * walls)
      throw std::invalid_argument("engine state ('dem'): the wall contact fields have different lengths");
}

// Every slot out of contact (zeros: the force loop's invariant), then the contacts in force.
void scatter_contacts(const ContactHistory& c, DemData& data) {
  for (auto* slots : {&data.pairs, &data.wall_contacts})
    for (ContactSlot& slot : *slots) {
      slot.touching = false;
      slot.overlap_ratio = 0.0;
      slot.tangential_spring.setZero();
    }
  for (auto* outputs : {&data.pair_force, &data.pair_torque_a, &data.pair_torque_b, &data.wall_contact_force,
                        &data.wall_contact_torque})
    for (Eigen::Vector3d& v : *outputs) v.setZero();
  for (std::size_t i = 0; i < c.pair_spring.size(); ++i) {
    const std::size_t p = slot_index(data.pairs, {c.pair_spheres[2 * i], c.pair_spheres[2 * i + 1]},
                                     [](const ContactSlot& s) { return std::pair{s.a, s.b}; });
    data.pairs[p].touching = true;
    data.pairs[p].tangential_spring = c.pair_spring[i];
    data.pairs[p].overlap_ratio = c.pair_overlap_ratio[i];
    data.pair_force[p] = c.pair_force[i];
    data.pair_torque_a[p] = c.pair_torque_a[i];
    data.pair_torque_b[p] = c.pair_torque_b[i];
  }
  for (std::size_t i = 0; i < c.wall_contact_spring.size(); ++i) {
    const std::size_t w = slot_index(data.wall_contacts, {c.wall_contact_ends[2 * i], c.wall_contact_ends[2 * i + 1]},
                                     [](const ContactSlot& s) { return std::pair{s.b, s.a}; });
    data.wall_contacts[w].touching = true;
    data.wall_contacts[w].tangential_spring = c.wall_contact_spring[i];
    data.wall_contacts[w].overlap_ratio = c.wall_contact_overlap_ratio[i];
    data.wall_contact_force[w] = c.wall_contact_force[i];
    data.wall_contact_torque[w] = c.wall_contact_torque[i];
  }
}

}  // namespace

scene::EngineState DemEngine::save_state() const {
  const ContactHistory contacts = gather_contacts(data_);
  scene::EngineState state;
  core::StateWriter writer(state, backend_name(), kStateVersion);
  visit_state(data_, contacts, writer);
  return state;
}

void DemEngine::restore_state(const scene::EngineState& state) {
  // Read into a copy: a blob refused for its name, version or fields leaves the engine as it was.
  DemData restored = data_;
  ContactHistory contacts;
  core::StateReader reader(state, backend_name(), kStateVersion);
  visit_state(restored, contacts, reader);
  reader.finish();
  check_contact_lengths(contacts);
  data_ = std::move(restored);
  data_.time = static_cast<double>(data_.steps) * model_.time_step;
  if (model_.features.clumps)
    for (std::size_t b = 0; b < data_.orientation.size(); ++b) data_.rotation[b] = data_.orientation[b].toRotationMatrix();
  // The lists of the last build, from its positions, walls and sizes.
  const double size_scale = data_.size_scale;
  const std::vector<Eigen::Vector3d> wall_point = data_.wall_point;
  const std::int64_t builds = data_.neighbour_builds;
  scale_spheres(data_.size_scale_at_build);
  data_.sphere_position = data_.sphere_position_at_build;
  data_.wall_point = data_.wall_point_at_build;
  build_neighbour_lists(model_, data_);
  data_.neighbour_builds = builds;
  data_.wall_point = wall_point;
  scale_spheres(size_scale);
  update_sphere_positions();
  scatter_contacts(contacts, data_);
}

}  // namespace shearbox::dem
