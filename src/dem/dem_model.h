// The DEM engine's runtime model (immutable: built once from the world definition) and data (all
// mutable state, the growth stage's size scale included), in per-field arrays as MuJoCo's
// mjModel / mjData. Shapes are given in the comments.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/contact_parameters.h"
#include "dem/contact_records.h"
#include "dem/team_shares.h"
#include "dem/wall_geometry.h"
#include "scene/scene_spec.h"

namespace shearbox::dem {

using core::ContactParameters;
using core::ContactTable;

// What the scene uses; the step is specialised on these so a scene pays only for its features.
struct Features {
  bool clumps = false;    // some body has more than one sphere (else sphere == body)
  bool friction = false;  // some interaction has friction > 0 (else no tangential history)
  bool walls = false;     // the scene has walls (else no wall loop)
};

struct DemModel {
  Features features;
  scene::ContactLaw contact_law = scene::ContactLaw::hertz_mindlin;
  scene::RotationScheme rotation_scheme = scene::RotationScheme::splitting;
  double time_step = 0.0;          // s
  double reference_overlap = 0.1;  // of the smaller radius (linear law's stiffness)
  // m, the Verlet skin of the first build = neighbour_skin * smallest radius; the lists' skin now
  // is DemData::skin, which adaptive_skin lets the rebuilds move within [skin_min, skin_max]
  double skin = 0.0;
  bool adaptive_skin = false;
  double skin_min = 0.0;  // m
  double skin_max = 0.0;  // m
  // m, full size; times DemData::size_scale it is exactly the largest radius now (rounding is
  // monotonic), found without a scan of the spheres
  double largest_sphere_radius = 0.0;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // m/s^2
  ContactTable contacts;

  // spheres [sphere_count]
  std::vector<std::int32_t> sphere_body;
  std::vector<Eigen::Vector3d> sphere_offset;  // m, body frame, full size (as defined)
  std::vector<double> sphere_radius;           // m, full size (as defined)
  std::vector<std::int32_t> sphere_material;

  // bodies [body_count]; a body's spheres are contiguous from body_first_sphere
  std::vector<double> body_mass;                      // kg
  std::vector<double> body_inverse_mass;              // 1/kg
  std::vector<Eigen::Vector3d> body_inertia;          // kg m^2, principal
  std::vector<Eigen::Vector3d> body_inverse_inertia;  // 1/(kg m^2)
  std::vector<std::int32_t> body_first_sphere;
  std::vector<std::int32_t> body_sphere_count;
  std::vector<std::int32_t> body_smallest_sphere;  // sizes scale together: fixed during growth

  // walls [wall_count]
  std::vector<WallGeometry> wall_geometry;
  std::vector<std::int32_t> wall_material;

  std::int64_t sphere_count() const { return static_cast<std::int64_t>(sphere_radius.size()); }
  std::int64_t body_count() const { return static_cast<std::int64_t>(body_mass.size()); }
  std::int64_t wall_count() const { return static_cast<std::int64_t>(wall_geometry.size()); }
};

// One candidate contact of the Verlet list: two spheres of different bodies (a the one of the
// smaller input index, so that the arithmetic does not depend on the layout), or a sphere (b) and
// a wall (a). Each contact writes only its own slot (and its record or its entries of the output
// arrays of DemData); bodies gather in a fixed order. Its spring, whether it touches, its outputs
// and its overlap are not here: the first three are held apart, read only by the contacts in
// force (a pair candidate out of contact costs its 8 bytes, its record index and a distance
// test), and the overlap is derived from the positions where it is shown (contact_geometry.h).
struct ContactSlot {
  std::int32_t a;  // sphere index (pairs) or wall index (wall contacts)
  std::int32_t b;  // sphere index; for pairs, the sphere of the larger input index
};
// Hot: every candidate contact reads its slot each step. A change of layout is deliberate
// (measure it with bench/speed: bytes per sphere and the cost per sphere-step).
static_assert(sizeof(ContactSlot) == 8, "ContactSlot is hot: keep it at 8 bytes or restate its size");

// One thread's share of a step's reductions, a cache line of its own (no false sharing).
struct alignas(64) ThreadPartials {
  std::int64_t contacts = 0;            // contacts in force (pairs and walls)
  std::int64_t particle_contacts = 0;   // sphere-sphere contacts in force
  double max_overlap_ratio = 0.0;
  double largest_move_squared[2] = {0.0, 0.0};  // m^2, the two largest sphere moves since the build
  std::int64_t failed_body = INT64_MAX;  // first runaway body (none: above any body)
};
// Hot: every thread writes its own each step. 8 + 8 + 8 + 16 + 8 bytes, padded to its cache line.
static_assert(sizeof(ThreadPartials) == 64, "ThreadPartials must fill one cache line exactly");

struct DemData {
  double time = 0.0;        // s
  std::int64_t steps = 0;
  // of the spheres now, relative to the model's (the growth stage): a sphere's size is the model's
  // times this, made where it is read (sphere_radius_now, sphere_offset_now), not held per sphere
  double size_scale = 1.0;

  // The layout (spatial_order.h): bodies and spheres are stored in an order along a space-filling
  // curve, laid out afresh at every neighbour rebuild; everything the engine shows (and its state
  // blob) names them by their input index. Every per-body and per-sphere array of the data, and of
  // the engine's laid-out copy of the model (DemEngine::laid_out_; the model itself stays in input
  // order), is in slot order. [body_count], [sphere_count]:
  std::vector<std::int32_t> body_id;      // input index of the body in each slot
  std::vector<std::int32_t> body_slot;    // slot of each input body
  std::vector<std::int32_t> sphere_id;    // input index of the sphere in each slot
  std::vector<std::int32_t> sphere_slot;  // slot of each input sphere

  // bodies [body_count]
  std::vector<Eigen::Vector3d> position;          // m, centre of mass
  std::vector<Eigen::Quaterniond> orientation;    // body -> space
  std::vector<Eigen::Vector3d> velocity;          // m/s
  std::vector<Eigen::Vector3d> angular_velocity;  // rad/s, space frame
  // clumps only [body_count]: the state the rotation schemes integrate, and R(q) of this step
  std::vector<Eigen::Vector3d> body_angular_velocity;  // rad/s, body frame
  std::vector<Eigen::Matrix3d> rotation;               // body -> space, R(orientation)
  std::vector<Eigen::Vector3d> force;             // N, total, space frame
  std::vector<Eigen::Vector3d> torque;            // N m, about the centre of mass, space frame
  // N; empty while no body has one (the scenes: only tests push bodies), 24 bytes a body saved
  std::vector<Eigen::Vector3d> external_force;

  // spheres [sphere_count]
  std::vector<Eigen::Vector3d> sphere_position;           // m, space frame
  std::vector<Eigen::Vector3d> sphere_position_at_build;  // m, at the last neighbour rebuild

  // walls [wall_count]
  std::vector<Eigen::Vector3d> wall_point;     // m
  std::vector<Eigen::Vector3d> wall_velocity;  // m/s
  std::vector<Eigen::Vector3d> wall_force;     // N, of the particles on the wall
  std::vector<Eigen::Vector3d> wall_point_at_build;
  double largest_radius_at_build = 0.0;  // m, radii grow during the growth stage
  double size_scale_at_build = 1.0;      // the size scale at the last neighbour rebuild
  double skin = 0.0;                     // m, the skin the lists were built with (neighbour_list.h)
  std::int64_t steps_at_build = 0;       // `steps` when the lists were built

  // contacts
  std::vector<ContactSlot> pairs;          // sorted by (min(a, b), max(a, b)), slots
  std::vector<ContactSlot> wall_contacts;  // sorted by (b, a)
  // [wall_contacts]: the wall slots in input order of their spheres (then wall), the order of the
  // walls' force sums whatever the layout.
  std::vector<std::int32_t> wall_sum_order;
  // What the slots in contact hold (contact_records.h): their force, contact point and spring,
  // apart from the slots, so that a candidate out of contact reads none of them, and held only
  // while in contact. A body's torque is not stored but made by the gather from the force and the
  // contact point, (point - centre of mass) x force: the arithmetic the force loop did when it
  // stored torques. [pairs]: the slot's record (its element of the record arrays), kNoRecord out
  // of contact; the records in use of each block of slots; the records' arrays, [pairs], of which
  // only the pages written take memory (the springs' empty without friction).
  std::vector<std::int32_t> pair_record;
  std::vector<ContactRecordBlock> pair_blocks;  // [ceil(pairs / kRecordBlockSlots)]
  PagedArray<ContactOutput> pair_outputs;
  PagedArray<Eigen::Vector3d> pair_springs;  // m, xi, in the tangent plane
  // [wall_contacts], zeros out of contact (a few wall candidates a sphere of the walls' layers):
  std::vector<Eigen::Vector3d> wall_contact_spring;  // m; empty without friction
  std::vector<std::uint8_t> wall_contact_touching;
  std::vector<Eigen::Vector3d> wall_contact_force;  // N, on the sphere (the wall gets minus this)
  std::vector<Eigen::Vector3d> wall_contact_point;  // m, space frame
  // Per sphere, the slots that act on it, CSR [sphere_count + 1] -> entries, in input order of the
  // other sphere (the order of the sums whatever the layout). An entry p >= 0 is pairs[p] with the
  // sphere as b; ~p is pairs[p] with the sphere as a.
  std::vector<std::int32_t> sphere_pair_start;
  std::vector<std::int32_t> sphere_pair_entries;
  // [sphere_count]: bit k set when entry k of the sphere's row is in contact (touching_rows.h)
  std::vector<std::uint64_t> sphere_pair_touching;
  std::vector<std::int32_t> sphere_wall_start;  // CSR into wall_contacts (contiguous per sphere)
  std::int64_t neighbour_builds = 0;

  // statistics of the last step
  std::int64_t contact_count = 0;           // all contacts in force
  std::int64_t particle_contact_count = 0;  // sphere-sphere contacts in force
  double max_overlap_ratio = 0.0;

  // What each thread of the step's team found in its share of a loop [team]; combined by one
  // thread after a barrier. Every combination is order-free (integer sums, maxima, minima), so
  // the totals do not depend on the team.
  std::vector<ThreadPartials> thread_partials;
  // Each thread's share of the drift (of the bodies' rotation batches), of the pair loop (of its
  // blocks) and of the gather (of the bodies), following the threads' times (team_shares.h). Not
  // state: no result depends on them, and the state blob does not hold them.
  TeamShares drift_shares;
  TeamShares pair_shares;
  TeamShares body_shares;
};

// Pair slot p in contact (it holds a record) or not.
[[gnu::always_inline]] inline bool pair_in_contact(const DemData& data, std::int64_t p) {
  return data.pair_record[static_cast<std::size_t>(p)] != kNoRecord;
}
// The force and contact point of pair slot p, which touches.
[[gnu::always_inline]] inline const ContactOutput& pair_output(const DemData& data, std::int64_t p) {
  return data.pair_outputs[static_cast<std::size_t>(data.pair_record[static_cast<std::size_t>(p)])];
}
// The spring of pair slot p, which touches (zero without friction, which holds none).
inline Eigen::Vector3d pair_spring(const DemData& data, std::int64_t p) {
  return data.pair_springs.empty() ? Eigen::Vector3d::Zero()
                                   : data.pair_springs[static_cast<std::size_t>(data.pair_record[static_cast<std::size_t>(p)])];
}

// Pair slot p takes a record of its block, zeroed (outputs, and the spring with friction), or
// gives its record back. By the thread that holds p's block (contact_records.h).
inline void open_pair_record(DemData& data, std::int64_t p, bool friction) {
  const std::int64_t block = p >> kRecordBlockShift;
  const std::int64_t record = (block << kRecordBlockShift) + data.pair_blocks[static_cast<std::size_t>(block)].take();
  data.pair_outputs.construct(static_cast<std::size_t>(record), {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  if (friction) data.pair_springs.construct(static_cast<std::size_t>(record), Eigen::Vector3d::Zero());
  data.pair_record[static_cast<std::size_t>(p)] = static_cast<std::int32_t>(record);
}
inline void close_pair_record(DemData& data, std::int64_t p) {
  std::int32_t& record = data.pair_record[static_cast<std::size_t>(p)];
  data.pair_blocks[static_cast<std::size_t>(p >> kRecordBlockShift)].give_back(
      static_cast<std::int32_t>(record & (kRecordBlockSlots - 1)));
  record = kNoRecord;
}
// No slot of data.pairs in contact, and room for a record each (address space, not memory).
inline void reset_pair_records(DemData& data, bool friction) {
  const std::size_t pair_count = data.pairs.size();
  data.pair_record.assign(pair_count, kNoRecord);
  data.pair_blocks.assign((pair_count + kRecordBlockSlots - 1) / kRecordBlockSlots, {});
  data.pair_outputs = PagedArray<ContactOutput>(pair_count);
  data.pair_springs = friction ? PagedArray<Eigen::Vector3d>(pair_count) : PagedArray<Eigen::Vector3d>();
}

// Sphere s's radius (m) and body-frame offset (m) now: the model's, at full size, times the size
// scale. Made where read rather than held per sphere (32 bytes a sphere): the same product, so
// the same bits.
[[gnu::always_inline]] inline double sphere_radius_now(const DemModel& model, const DemData& data, std::int64_t s) {
  return model.sphere_radius[static_cast<std::size_t>(s)] * data.size_scale;
}
[[gnu::always_inline]] inline Eigen::Vector3d sphere_offset_now(const DemModel& model, const DemData& data,
                                                                std::int64_t s) {
  return model.sphere_offset[static_cast<std::size_t>(s)] * data.size_scale;
}

}  // namespace shearbox::dem
