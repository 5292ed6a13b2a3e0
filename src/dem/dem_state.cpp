// The DEM engine's state blob (core/engine.h save_state / restore_state): every field of DemData
// that the next step reads, listed once (visit_state) for saving and for restoring. Derived data
// is not saved but recomputed alike: the time (steps x dt), R(q) of the clumps, the sphere
// positions, the contact points, and the neighbour lists, built again from the positions and
// sizes of their last build so that the same contacts are candidates and the lists expire at the
// same step. The contacts' overlaps and torques are saved, as version 1 has them (the committed
// packings of results/compare are such blobs), though the engine no longer stores them: they are
// derived from the positions, sizes and forces when saved, and not read back.
//
// The blob is in input order whatever the engine's layout (spatial_order.h): bodies and spheres
// by their input index, the contacts in the order of the input layout's slots. So its content is
// that of the engine before the layout (no version for the layout). A restored engine starts from
// the identity layout and lays itself out again at the rebuild (a function of the positions at
// the last build, so the same layout as the run that saved it), with the skin of that build.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "core/state_fields.h"
#include "dem/contact_geometry.h"
#include "dem/dem_engine.h"
#include "dem/neighbour_list.h"
#include "dem/spatial_order.h"
#include "dem/sphere_placement.h"
#include "dem/touching_rows.h"

namespace shearbox::dem {
namespace {

using core::FieldLength;

// Version 2 of the "dem" state: version 1's fields and the lists' skin and build step (the
// adaptive skin's, neighbour_list.h). A change of the field list is a new version. Version 1
// blobs (the committed packings of results/compare) are read too: their lists had the scene's
// skin, which the engine was built with. Blobs of other versions are refused by StateReader.
constexpr std::int64_t kStateVersion = 2;
constexpr std::int64_t kFirstReadVersion = 1;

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
void visit_state(std::int64_t version, Data& d, Contacts& c, Visit&& visit) {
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
  if (version >= 2) {
    visit("skin", d.skin);
    visit("steps_at_build", d.steps_at_build);
  }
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

// The fields visit_state reads, gathered from the layout's slots into input order (the rest left
// empty: this copy is only written out).
DemData in_input_order(const DemData& data) {
  DemData input;
  input.steps = data.steps;
  input.size_scale = data.size_scale;
  auto gather = [](const auto& values, const std::vector<std::int32_t>& slot_of_input) {
    std::remove_cvref_t<decltype(values)> gathered;
    if (values.empty()) return gathered;  // clump-only state of a sphere scene
    gathered.reserve(slot_of_input.size());
    for (const std::int32_t slot : slot_of_input) gathered.push_back(values[static_cast<std::size_t>(slot)]);
    return gathered;
  };
  input.position = gather(data.position, data.body_slot);
  input.orientation = gather(data.orientation, data.body_slot);
  input.velocity = gather(data.velocity, data.body_slot);
  input.angular_velocity = gather(data.angular_velocity, data.body_slot);
  input.body_angular_velocity = gather(data.body_angular_velocity, data.body_slot);
  input.force = gather(data.force, data.body_slot);
  input.torque = gather(data.torque, data.body_slot);
  // None set: the zeros a blob has always held (version 1).
  input.external_force = data.external_force.empty() ? std::vector<Eigen::Vector3d>(data.body_slot.size(), Eigen::Vector3d::Zero())
                                                     : gather(data.external_force, data.body_slot);
  input.wall_point = data.wall_point;
  input.wall_velocity = data.wall_velocity;
  input.wall_force = data.wall_force;
  input.neighbour_builds = data.neighbour_builds;
  input.size_scale_at_build = data.size_scale_at_build;
  input.sphere_position_at_build = gather(data.sphere_position_at_build, data.sphere_slot);
  input.wall_point_at_build = data.wall_point_at_build;
  input.skin = data.skin;
  input.steps_at_build = data.steps_at_build;
  input.contact_count = data.contact_count;
  input.particle_contact_count = data.particle_contact_count;
  input.max_overlap_ratio = data.max_overlap_ratio;
  return input;
}

// The contacts in force in the input layout's slot order (pairs by input (a, b), wall contacts
// by (input sphere, wall)), spheres by input index; one element per contact.
ContactHistory gather_contacts(const DemModel& model, const DemData& data) {
  ContactHistory c;
  ContactGeometry geometry;
  // The spheres where a restored engine places them: from the bodies and the sizes now (the
  // growth stage's hook may have set new sizes after the step placed the spheres).
  std::vector<Eigen::Vector3d> placed(static_cast<std::size_t>(model.sphere_count()));
  place_spheres(model, data, placed);
  for (const std::int32_t p : touching_pairs_in_input_order(data)) {
    const auto pair = static_cast<std::size_t>(p);
    const ContactSlot& slot = data.pairs[pair];
    c.pair_spheres.insert(c.pair_spheres.end(), {data.sphere_id[static_cast<std::size_t>(slot.a)],
                                                 data.sphere_id[static_cast<std::size_t>(slot.b)]});
    c.pair_spring.push_back(pair_spring(data, p));
    c.pair_force.push_back(pair_output(data, p).force);
    // Derived from the positions and sizes now (a restored engine derives them alike): zeros for a
    // contact the sizes set after its step's forces (the growth stage's hook) have parted.
    const Eigen::Vector3d& force = c.pair_force.back();
    if (pair_contact_geometry(model, data, placed, slot.a, slot.b, geometry)) {
      c.pair_overlap_ratio.push_back(geometry.overlap_ratio());
      c.pair_torque_a.push_back(force.cross(geometry.point - data.position[model.sphere_body[slot.a]]));
      c.pair_torque_b.push_back((geometry.point - data.position[model.sphere_body[slot.b]]).cross(force));
    } else {
      c.pair_overlap_ratio.push_back(0.0);
      c.pair_torque_a.push_back(Eigen::Vector3d::Zero());
      c.pair_torque_b.push_back(Eigen::Vector3d::Zero());
    }
  }
  for (const std::int32_t w : data.wall_sum_order) {
    const auto contact = static_cast<std::size_t>(w);
    if (!data.wall_contact_touching[contact]) continue;
    const ContactSlot& slot = data.wall_contacts[contact];
    c.wall_contact_ends.insert(c.wall_contact_ends.end(), {data.sphere_id[static_cast<std::size_t>(slot.b)], slot.a});
    c.wall_contact_spring.push_back(data.wall_contact_spring.empty() ? Eigen::Vector3d::Zero()
                                                                     : data.wall_contact_spring[contact]);
    c.wall_contact_force.push_back(data.wall_contact_force[contact]);
    const Eigen::Vector3d& force = c.wall_contact_force.back();
    if (wall_contact_geometry(model, data, placed, slot.a, slot.b, geometry)) {
      c.wall_contact_overlap_ratio.push_back(geometry.overlap_ratio());
      c.wall_contact_torque.push_back((geometry.point - data.position[model.sphere_body[slot.b]]).cross(force));
    } else {
      c.wall_contact_overlap_ratio.push_back(0.0);
      c.wall_contact_torque.push_back(Eigen::Vector3d::Zero());
    }
  }
  return c;
}

// The index of the slot keyed `wanted` (in slots) in `slots`, sorted by `key`; throws, naming the
// contact by its input indices `named`, if none.
template <class Key>
std::size_t slot_index(const std::vector<ContactSlot>& slots, std::pair<std::int32_t, std::int32_t> wanted, Key key,
                       std::pair<std::int32_t, std::int32_t> named) {
  const auto it = std::lower_bound(slots.begin(), slots.end(), wanted,
                                   [&](const ContactSlot& s, const auto& k) { return key(s) < k; });
  if (it == slots.end() || key(*it) != wanted)
    throw std::invalid_argument("engine state ('dem'): a contact in force (" + std::to_string(named.first) + ", " +
                                std::to_string(named.second) +
                                ") is not among the candidates of the lists' last build: the state is of another world");
  return static_cast<std::size_t>(it - slots.begin());
}

// The slot of input sphere `id`; throws for an index outside this world.
std::int32_t sphere_slot_of(const DemData& data, std::int32_t id) {
  if (id < 0 || static_cast<std::size_t>(id) >= data.sphere_slot.size())
    throw std::invalid_argument("engine state ('dem'): a contact in force names sphere " + std::to_string(id) +
                                ", not among this world's " + std::to_string(data.sphere_slot.size()));
  return data.sphere_slot[static_cast<std::size_t>(id)];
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

// Every slot out of contact (zeros: the force loop's invariant), then the contacts in force: their
// springs and forces from the blob, their contact points derived from the restored positions and
// sizes as the force loop derives them (the blob's torques and overlaps are derived fields: not
// read back).
void scatter_contacts(const ContactHistory& c, const DemModel& model, DemData& data) {
  reset_pair_records(data, model.features.friction);
  std::fill(data.wall_contact_spring.begin(), data.wall_contact_spring.end(), Eigen::Vector3d::Zero());
  std::fill(data.wall_contact_touching.begin(), data.wall_contact_touching.end(), 0);
  for (auto* outputs : {&data.wall_contact_force, &data.wall_contact_point})
    for (Eigen::Vector3d& v : *outputs) v.setZero();
  ContactGeometry geometry;
  for (std::size_t i = 0; i < c.pair_spring.size(); ++i) {
    // Side a is the sphere of the smaller input index; the list is sorted by (min, max) slot.
    const std::pair named{c.pair_spheres[2 * i], c.pair_spheres[2 * i + 1]};
    const std::int32_t slot_a = sphere_slot_of(data, named.first);
    const std::int32_t slot_b = sphere_slot_of(data, named.second);
    const std::size_t p =
        slot_index(data.pairs, {std::min(slot_a, slot_b), std::max(slot_a, slot_b)},
                   [](const ContactSlot& s) { return std::pair{std::min(s.a, s.b), std::max(s.a, s.b)}; }, named);
    if (data.pairs[p].a != slot_a)
      throw std::invalid_argument("engine state ('dem'): the contact in force (" + std::to_string(named.first) + ", " +
                                  std::to_string(named.second) + ") is not named by the smaller input index first");
    open_pair_record(data, static_cast<std::int64_t>(p), model.features.friction);
    const auto record = static_cast<std::size_t>(data.pair_record[p]);
    if (model.features.friction) data.pair_springs[record] = c.pair_spring[i];  // none held without friction
    data.pair_outputs[record].force = c.pair_force[i];
    if (pair_contact_geometry(model, data, data.sphere_position, slot_a, slot_b, geometry))
      data.pair_outputs[record].point = geometry.point;
  }
  mark_touching_rows(data);
  for (std::size_t i = 0; i < c.wall_contact_spring.size(); ++i) {
    const std::pair named{c.wall_contact_ends[2 * i], c.wall_contact_ends[2 * i + 1]};
    const std::size_t w = slot_index(data.wall_contacts, {sphere_slot_of(data, named.first), named.second},
                                     [](const ContactSlot& s) { return std::pair{s.b, s.a}; }, named);
    const ContactSlot& slot = data.wall_contacts[w];
    data.wall_contact_touching[w] = 1;
    if (!data.wall_contact_spring.empty()) data.wall_contact_spring[w] = c.wall_contact_spring[i];
    data.wall_contact_force[w] = c.wall_contact_force[i];
    if (wall_contact_geometry(model, data, data.sphere_position, slot.a, slot.b, geometry))
      data.wall_contact_point[w] = geometry.point;
  }
}

}  // namespace

scene::EngineState DemEngine::save_state() const {
  const ContactHistory contacts = gather_contacts(laid_out_, data_);
  scene::EngineState state;
  core::StateWriter writer(state, backend_name(), kStateVersion);
  const DemData input = in_input_order(data_);
  visit_state(kStateVersion, input, contacts, writer);
  return state;
}

void DemEngine::restore_state(const scene::EngineState& state) {
  // Read into a copy: a blob refused for its name, version or fields leaves the engine as it was.
  DemData restored = data_;
  restored.external_force.resize(data_.position.size(), Eigen::Vector3d::Zero());  // a blob holds one a body
  ContactHistory contacts;
  const std::int64_t version =
      state.version >= kFirstReadVersion && state.version <= kStateVersion ? state.version : kStateVersion;
  core::StateReader reader(state, backend_name(), version);  // refuses any other version
  visit_state(version, restored, contacts, reader);
  if (version < 2) {  // the lists had the scene's skin; their build step is unknown: the blob's step
    restored.skin = laid_out_.skin;
    restored.steps_at_build = restored.steps;
  }
  reader.finish();
  check_contact_lengths(contacts);
  // All +0 (bit for bit: a -0 is kept, as it would sum): none set, none held.
  if (std::all_of(restored.external_force.begin(), restored.external_force.end(), [](const Eigen::Vector3d& f) {
        return std::bit_cast<std::uint64_t>(f.x()) == 0 && std::bit_cast<std::uint64_t>(f.y()) == 0 &&
               std::bit_cast<std::uint64_t>(f.z()) == 0;
      }))
    restored.external_force = {};
  data_ = std::move(restored);
  // The blob is in input order: the identity layout, until the rebuild below lays it out.
  laid_out_ = input_order_model(laid_out_, data_);  // the maps are still those of the old layout
  set_input_order(laid_out_, data_);
  data_.pairs.clear();  // slots of the old layout: no spring to carry (the blob's are scattered below)
  data_.wall_contacts.clear();
  data_.time = static_cast<double>(data_.steps) * laid_out_.time_step;
  if (laid_out_.features.clumps)
    for (std::size_t b = 0; b < data_.orientation.size(); ++b) data_.rotation[b] = data_.orientation[b].toRotationMatrix();
  // The lists (and the layout) of the last build, from its positions, walls and sizes.
  const double size_scale = data_.size_scale;
  const std::vector<Eigen::Vector3d> wall_point = data_.wall_point;
  const std::int64_t builds = data_.neighbour_builds;
  const std::int64_t steps_at_build = data_.steps_at_build;
  data_.size_scale = data_.size_scale_at_build;
  data_.sphere_position = data_.sphere_position_at_build;
  data_.wall_point = data_.wall_point_at_build;
  rebuild_neighbour_lists();
  data_.neighbour_builds = builds;
  data_.steps_at_build = steps_at_build;
  data_.wall_point = wall_point;
  data_.size_scale = size_scale;
  update_sphere_positions();
  scatter_contacts(contacts, laid_out_, data_);
  shown_step_ = -1;
}

}  // namespace shearbox::dem
