#include "dem/dem_engine.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "dem/contact_geometry.h"
#include "dem/contact_law.h"
#include "dem/neighbour_list.h"
#include "dem/rigid_body_integrator.h"
#include "dem/spatial_order.h"
#include "dem/sphere_placement.h"
#include "dem/touching_rows.h"

namespace shearbox::dem {
namespace {

// Scenes with fewer spheres run on one thread: waking a team costs more than it saves. The
// results do not depend on it (every slot is computed alike; sums are gathered in a fixed order).
constexpr std::int64_t kParallelMinimum = 512;

// ---- stage 3: forces, specialised on the contact law and friction, chosen once. ----

// This thread's partial sums (outside a parallel region: the only one).
ThreadPartials& partials_of_this_thread(DemData& data) {
  return data.thread_partials[static_cast<std::size_t>(omp_get_thread_num())];
}

// This thread's range of a loop's `count` iterations: its share in the step's team (as `shares`
// hold them), or all of them outside it (construction, new sizes: one thread).
TeamShares::Range share_of_this_thread(const TeamShares& shares, std::int64_t count) {
  if (omp_get_num_threads() != shares.team()) return {0, count};
  return shares.range(omp_get_thread_num(), count);
}

// The shares of the step's three shared loops: the drift, the pair loop and the gather.
std::array<TeamShares*, 3> loop_shares(DemData& data) {
  return {&data.drift_shares, &data.pair_shares, &data.body_shares};
}

// The seconds since `start` this thread spent on its share, for the next move of the shares.
void add_share_time(TeamShares& shares, double start) {
  if (omp_get_num_threads() == shares.team()) shares.add_time(omp_get_thread_num(), omp_get_wtime() - start);
}

// Adds one thread's contact count and largest overlap to its partials; combine_statistics sums
// them once every thread has passed a barrier.
void add_statistics(DemData& data, std::int64_t contacts, std::int64_t particle_contacts, double max_ratio) {
  ThreadPartials& partials = partials_of_this_thread(data);
  partials.contacts += contacts;
  partials.particle_contacts += particle_contacts;
  partials.max_overlap_ratio = std::max(partials.max_overlap_ratio, max_ratio);
}

// The step's statistics from the threads' partials: exact and order-free (an integer sum, a
// maximum), so the result does not depend on the team.
void combine_statistics(DemData& data) {
  data.contact_count = 0;
  data.particle_contact_count = 0;
  data.max_overlap_ratio = 0.0;
  for (ThreadPartials& partials : data.thread_partials) {
    data.contact_count += partials.contacts;
    data.particle_contact_count += partials.particle_contacts;
    data.max_overlap_ratio = std::max(data.max_overlap_ratio, partials.max_overlap_ratio);
    partials.contacts = 0;
    partials.particle_contacts = 0;
    partials.max_overlap_ratio = 0.0;
  }
}

// The force on each wall: serial, in input order of the spheres, the same sum for any team and
// any layout.
void sum_wall_forces(DemData& data) {
  for (auto& f : data.wall_force) f.setZero();
  for (const std::int32_t c : data.wall_sum_order)
    data.wall_force[data.wall_contacts[c].a] -= data.wall_contact_force[c];
}

// The stages below are called by every thread of the step's team (or outside any parallel
// region, by one): the wall loop is an `omp for` with a static schedule; the pair loop (and the
// drift and the gather, DemEngine::kick_drift and gather_and_kick) take each thread's share of
// a TeamShares (team_shares.h).
// A wall slot out of contact holds zeros (outputs and spring), a pair slot no record; either is
// written only when it leaves contact, so the untouched candidates of a Verlet list cost a
// distance test and no stores.
template <scene::ContactLaw kLaw, bool kFriction>
void pair_forces(const DemModel& model, DemData& data) {
  const double dt = model.time_step;
  const auto pair_count = static_cast<std::int64_t>(data.pairs.size());
  const auto block_count = static_cast<std::int64_t>(data.pair_blocks.size());
  std::int64_t contacts = 0;
  double max_ratio = 0.0;
  // Whole blocks to each thread: a block's records are opened and closed by one (contact_records.h).
  // No barrier: the wall loop writes other arrays; the gather waits for both (all_forces).
  const TeamShares::Range share = share_of_this_thread(data.pair_shares, block_count);
  for (std::int64_t block = share.begin; block < share.end; ++block) {
    const std::int64_t end = std::min(pair_count, (block + 1) * kRecordBlockSlots);
    for (std::int64_t p = block * kRecordBlockSlots; p < end; ++p) {
      const ContactSlot slot = data.pairs[p];
      ContactGeometry geometry;
      if (!pair_contact_geometry(model, data, data.sphere_position, slot.a, slot.b, geometry)) {
        if (pair_in_contact(data, p)) set_pair_touching(data, static_cast<std::int32_t>(p), false, kFriction);
        continue;
      }
      const std::int32_t body_a = model.sphere_body[slot.a];
      const std::int32_t body_b = model.sphere_body[slot.b];
      const Eigen::Vector3d arm_a = geometry.point - data.position[body_a];
      const Eigen::Vector3d arm_b = geometry.point - data.position[body_b];
      const ContactKinematics k = contact_kinematics(
          geometry, 1.0 / (model.body_inverse_mass[body_a] + model.body_inverse_mass[body_b]),
          data.velocity[body_b] - data.velocity[body_a] + data.angular_velocity[body_b].cross(arm_b) -
              data.angular_velocity[body_a].cross(arm_a));
      const ContactParameters& parameters =
          model.contacts(model.sphere_material[slot.a], model.sphere_material[slot.b]);
      if (!pair_in_contact(data, p)) set_pair_touching(data, static_cast<std::int32_t>(p), true, kFriction);
      const auto record = static_cast<std::size_t>(data.pair_record[p]);
      ContactOutput& output = data.pair_outputs[record];
      output.force = contact_force<kLaw, kFriction>(parameters, k, dt, model.reference_overlap,
                                                    kFriction ? &data.pair_springs[record] : nullptr);
      output.point = geometry.point;
      ++contacts;
      max_ratio = std::max(max_ratio, geometry.overlap_ratio());
    }
  }
  add_statistics(data, contacts, contacts, max_ratio);
}

template <scene::ContactLaw kLaw, bool kFriction>
void wall_forces(const DemModel& model, DemData& data) {
  const double dt = model.time_step;
  const auto slot_count = static_cast<std::int64_t>(data.wall_contacts.size());
  std::int64_t contacts = 0;
  double max_ratio = 0.0;
#pragma omp for schedule(static) nowait
  for (std::int64_t c = 0; c < slot_count; ++c) {
    const ContactSlot slot = data.wall_contacts[c];
    const std::int32_t sphere = slot.b;
    const std::int32_t wall = slot.a;
    ContactGeometry geometry;
    if (!wall_contact_geometry(model, data, data.sphere_position, wall, sphere, geometry)) {
      if (data.wall_contact_touching[c]) {
        data.wall_contact_touching[c] = 0;
        if constexpr (kFriction) data.wall_contact_spring[c].setZero();
        data.wall_contact_force[c].setZero();
        data.wall_contact_point[c].setZero();
      }
      continue;
    }
    const std::int32_t body = model.sphere_body[sphere];
    const Eigen::Vector3d arm = geometry.point - data.position[body];
    const ContactKinematics k =
        contact_kinematics(geometry, model.body_mass[body],
                           data.velocity[body] + data.angular_velocity[body].cross(arm) - data.wall_velocity[wall]);
    const ContactParameters& parameters = model.contacts(model.wall_material[wall], model.sphere_material[sphere]);
    data.wall_contact_force[c] = contact_force<kLaw, kFriction>(parameters, k, dt, model.reference_overlap,
                                                                kFriction ? &data.wall_contact_spring[c] : nullptr);
    data.wall_contact_point[c] = geometry.point;
    data.wall_contact_touching[c] = 1;
    ++contacts;
    max_ratio = std::max(max_ratio, geometry.overlap_ratio());
  }
  add_statistics(data, contacts, 0, max_ratio);
}

// One CSR entry's force and torque about `centre` added to a body's sums (p: side b, ~p: side a);
// the entry is in contact (its row's mask, or the test of a row too long for one, says so).
// Side a gets minus the force: sum - f and sum + (-f) are one operation in IEEE arithmetic, and
// arm x (-f) is f x arm to the bit (the same products, a subtraction's sign flipped), so one path
// serves both sides.
[[gnu::always_inline]] inline void add_pair_entry(const DemData& data, std::int32_t entry, const Eigen::Vector3d& centre,
                                                  Eigen::Vector3d& force, Eigen::Vector3d& torque) {
  const ContactOutput& output = pair_output(data, entry >= 0 ? entry : ~entry);
  const Eigen::Vector3d on_this_side = entry >= 0 ? output.force : Eigen::Vector3d(-output.force);
  force += on_this_side;
  torque += (output.point - centre).cross(on_this_side);
}

// Body b's force and torque: gravity, its external force and the slots of its spheres in CSR
// order (fixed whatever the threads and the layout). A slot's torque on the body is
// (point - centre) x force, the force on this body's side. A row's entries out of contact are
// skipped by its mask (touching_rows.h); a row too long for one tests each entry.
inline void gather_body_force(const DemModel& model, DemData& data, std::int64_t b) {
  // Without external forces, + 0 all the same: the sum it has always been (it turns a -0 of m g into +0).
  Eigen::Vector3d force =
      model.body_mass[b] * model.gravity + (data.external_force.empty() ? Eigen::Vector3d::Zero() : data.external_force[b]);
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& centre = data.position[b];
  const std::int32_t first = model.body_first_sphere[b];
  for (std::int32_t s = first; s < first + model.body_sphere_count[b]; ++s) {
    const std::int32_t start = data.sphere_pair_start[s];
    if (row_is_masked(data, s)) {
      for (std::uint64_t mask = data.sphere_pair_touching[s]; mask != 0; mask &= mask - 1)
        add_pair_entry(data, data.sphere_pair_entries[start + std::countr_zero(mask)], centre, force, torque);
    } else {
      for (std::int32_t e = start; e < data.sphere_pair_start[s + 1]; ++e) {
        const std::int32_t entry = data.sphere_pair_entries[e];
        if (pair_in_contact(data, entry >= 0 ? entry : ~entry)) add_pair_entry(data, entry, centre, force, torque);
      }
    }
    for (std::int32_t c = data.sphere_wall_start[s]; c < data.sphere_wall_start[s + 1]; ++c) {
      force += data.wall_contact_force[c];
      torque += (data.wall_contact_point[c] - centre).cross(data.wall_contact_force[c]);
    }
  }
  data.force[b] = force;
  data.torque[b] = torque;
}

template <scene::ContactLaw kLaw, bool kFriction>
void all_forces(const DemModel& model, DemData& data) {
  // The loops have no barrier of their own: this one makes every slot visible to the gather that
  // follows (DemEngine::gather_and_kick in a step, compute_forces outside). A thread's time on
  // both loops moves its share of the pair loop. The statistics and the wall sums are combined
  // after the kick's barrier (DemEngine::step), or by compute_forces.
  const double start = omp_get_wtime();
  pair_forces<kLaw, kFriction>(model, data);
  if (model.features.walls) wall_forces<kLaw, kFriction>(model, data);
  add_share_time(data.pair_shares, start);
#pragma omp barrier
}

// Without friction no tangential spring is kept; clumps differ from spheres only in stages 1 and 4.
DemEngine::ForceStage force_stage(const DemModel& model) {
  const bool friction = model.features.friction;
  if (model.contact_law == scene::ContactLaw::hertz_mindlin)
    return friction ? all_forces<scene::ContactLaw::hertz_mindlin, true> : all_forces<scene::ContactLaw::hertz_mindlin, false>;
  return friction ? all_forces<scene::ContactLaw::linear, true> : all_forces<scene::ContactLaw::linear, false>;
}

std::string failure_message(std::int64_t step, const std::string& what) {
  std::ostringstream message;
  message << "numerical failure at step " << step << ": " << what;
  return message.str();
}

}  // namespace

DemEngine::DemEngine(const protocol::WorldDefinition& world, const scene::DemNumerics& numerics) {
  if (world.bodies.empty()) throw std::invalid_argument("the DEM engine needs at least one body");
  protocol::check_bodies(world);
  // The model is built in input order: the identity layout, until the first neighbour build.
  laid_out_.contact_law = numerics.contact_law;
  laid_out_.rotation_scheme = numerics.rotation_scheme;
  laid_out_.reference_overlap = numerics.reference_overlap;
  laid_out_.gravity = world.gravity;
  laid_out_.contacts = ContactTable(world.materials, world.interactions, numerics.contact_law);

  // Every array at its exact size (no growth slack: memory per sphere is a target, issue 17).
  std::size_t sphere_total = 0;
  for (const auto& body : world.bodies) sphere_total += body.sphere_count();
  for (auto* spheres : {&laid_out_.sphere_body, &laid_out_.sphere_material}) spheres->reserve(sphere_total);
  laid_out_.sphere_offset.reserve(sphere_total);
  laid_out_.sphere_radius.reserve(sphere_total);
  const std::size_t body_total = world.bodies.size();
  for (auto* bodies : {&laid_out_.body_first_sphere, &laid_out_.body_sphere_count, &laid_out_.body_smallest_sphere})
    bodies->reserve(body_total);
  for (auto* bodies : {&laid_out_.body_mass, &laid_out_.body_inverse_mass}) bodies->reserve(body_total);
  for (auto* bodies : {&laid_out_.body_inertia, &laid_out_.body_inverse_inertia}) bodies->reserve(body_total);
  for (auto* bodies : {&data_.position, &data_.velocity, &data_.angular_velocity}) bodies->reserve(body_total);
  data_.orientation.reserve(body_total);
  for (const auto& body : world.bodies) {
    const auto body_index = static_cast<std::int32_t>(laid_out_.body_mass.size());
    laid_out_.body_first_sphere.push_back(static_cast<std::int32_t>(laid_out_.sphere_radius.size()));
    laid_out_.body_sphere_count.push_back(static_cast<std::int32_t>(body.sphere_count()));
    laid_out_.body_mass.push_back(body.mass);
    laid_out_.body_inverse_mass.push_back(1.0 / body.mass);
    laid_out_.body_inertia.push_back(body.principal_moments);
    laid_out_.body_inverse_inertia.push_back(body.principal_moments.cwiseInverse());
    std::size_t smallest = 0;  // the first of the smallest
    for (std::size_t s = 1; s < body.sphere_count(); ++s)
      if (body.sphere_radius(s) < body.sphere_radius(smallest)) smallest = s;
    laid_out_.body_smallest_sphere.push_back(laid_out_.body_first_sphere.back() + static_cast<std::int32_t>(smallest));
    for (std::size_t s = 0; s < body.sphere_count(); ++s) {
      laid_out_.sphere_body.push_back(body_index);
      laid_out_.sphere_offset.push_back(body.sphere_offset(s));
      laid_out_.sphere_radius.push_back(body.sphere_radius(s));
      laid_out_.sphere_material.push_back(body.material);
    }
    if (body.sphere_count() > 1) laid_out_.features.clumps = true;
    data_.position.push_back(body.position);
    data_.orientation.push_back(body.orientation.normalized());
    data_.velocity.push_back(body.velocity);
    data_.angular_velocity.push_back(body.angular_velocity);
  }
  set_input_order(laid_out_, data_);
  for (const auto& wall : world.walls) {
    const Eigen::Vector3d normal = wall.normal.normalized();
    laid_out_.wall_geometry.push_back(
        {wall.shape, normal, wall.axis_u, normal.cross(wall.axis_u), wall.half_length_u, wall.half_length_v});
    laid_out_.wall_material.push_back(wall.material);
    data_.wall_point.push_back(wall.point);
    data_.wall_velocity.push_back(wall.velocity);
  }
  laid_out_.features.friction = laid_out_.contacts.any_friction();
  laid_out_.features.walls = !world.walls.empty();
  const double smallest_radius = *std::min_element(laid_out_.sphere_radius.begin(), laid_out_.sphere_radius.end());
  laid_out_.skin = numerics.neighbour_skin * smallest_radius;
  laid_out_.adaptive_skin = numerics.adaptive_skin;
  // The adaptive skin's bounds, in smallest radii: below 0.1 a list lasts a few steps of any
  // motion; above 2 a sphere's candidates are a shell thicker than its diameter.
  laid_out_.skin_min = std::min(laid_out_.skin, 0.1 * smallest_radius);
  laid_out_.skin_max = std::max(laid_out_.skin, 2.0 * smallest_radius);
  data_.skin = laid_out_.skin;
  laid_out_.largest_sphere_radius = *std::max_element(laid_out_.sphere_radius.begin(), laid_out_.sphere_radius.end());

  force_stage_ = force_stage(laid_out_);
  critical_step_ = core::critical_time_step(world, laid_out_.contacts, laid_out_.reference_overlap);
  laid_out_.time_step = core::chosen_time_step(numerics, critical_step_.limit);
  threads_ = numerics.threads > 0 ? numerics.threads : omp_get_max_threads();

  const auto body_count = world.bodies.size();
  if (laid_out_.features.clumps) set_body_frames();
  data_.force.assign(body_count, Eigen::Vector3d::Zero());
  data_.torque.assign(body_count, Eigen::Vector3d::Zero());
  data_.sphere_position.resize(laid_out_.sphere_radius.size());
  data_.wall_force.assign(world.walls.size(), Eigen::Vector3d::Zero());
  update_sphere_positions();
  rebuild_neighbour_lists();
  compute_forces();
}

// Called by every thread of the step's team, or by one outside a parallel region (where the
// worksharing constructs below bind to that thread alone): the layout and a build's first part
// by one thread, the candidate search and the finish shared out (neighbour_list.h).
void DemEngine::rebuild_neighbour_lists() {
#pragma omp single
  {
    keep_contacts_in_force(data_, neighbour_build_);
    const std::vector<std::int32_t> body_order = spatial_body_order(laid_out_, data_);
    if (!body_order.empty()) renumber_contacts_in_force(apply_body_order(body_order, laid_out_, data_), neighbour_build_);
    begin_neighbour_build(laid_out_, data_, neighbour_build_, omp_get_num_threads());
  }
  search_neighbour_candidates(laid_out_, data_, neighbour_build_);
  finish_neighbour_build(laid_out_, data_, neighbour_build_);
}

void DemEngine::set_body_frames() {
  data_.rotation.resize(data_.orientation.size());
  data_.body_angular_velocity.resize(data_.orientation.size());
  for (std::size_t b = 0; b < data_.orientation.size(); ++b) {
    data_.rotation[b] = data_.orientation[b].toRotationMatrix();
    data_.body_angular_velocity[b] = data_.rotation[b].transpose() * data_.angular_velocity[b];
  }
}

void DemEngine::set_size_scale(double factor) {
  data_.size_scale = factor;
  if (in_step_) return;  // the next drift places the spheres
  // Between steps the forces of the last step must be those of the new sizes, as the first half
  // kick of the next step uses them.
  update_sphere_positions();
  rebuild_neighbour_lists();
  compute_forces();
}

// Outside a step (construction, new sizes): one thread computes the forces and their sums.
void DemEngine::compute_forces() {
  data_.thread_partials.assign(1, ThreadPartials{});
  force_stage_(laid_out_, data_);
  for (std::int64_t b = 0; b < laid_out_.body_count(); ++b) gather_body_force(laid_out_, data_, b);
  combine_statistics(data_);
  sum_wall_forces(data_);
}

void DemEngine::update_sphere_positions() { place_spheres(laid_out_, data_, data_.sphere_position); }

// Stage 1: the first half kick and the drift of each body and, in the same pass, its spheres'
// positions (as update_sphere_positions) and each thread's two largest sphere moves since the last
// neighbour build (for neighbour_rebuild_due). The bodies go in batches of kRotationBatch, whose
// clumps turn together (kick_and_turn_clumps): the same arithmetic per body, in SIMD lanes.
template <bool kClumps>
void DemEngine::kick_drift() {
  const double dt = laid_out_.time_step;
  const std::int64_t body_count = laid_out_.body_count();
  const bool splitting = laid_out_.rotation_scheme == scene::RotationScheme::splitting;
#pragma omp single nowait
  for (std::size_t w = 0; w < data_.wall_point.size(); ++w) data_.wall_point[w] += dt * data_.wall_velocity[w];
  double largest[2] = {0.0, 0.0};
  const std::int64_t batch_count = (body_count + kRotationBatch - 1) / kRotationBatch;
  const double start = omp_get_wtime();
  const TeamShares::Range share = share_of_this_thread(data_.drift_shares, batch_count);
  for (std::int64_t batch = share.begin; batch < share.end; ++batch) {
    const std::int64_t first = batch * kRotationBatch;
    const std::int64_t end = std::min(first + kRotationBatch, body_count);
    for (std::int64_t b = first; b < end; ++b) {
      data_.velocity[b] += 0.5 * dt * laid_out_.body_inverse_mass[b] * data_.force[b];
      data_.position[b] += dt * data_.velocity[b];
      if constexpr (!kClumps) {
        // A sphere: isotropic, no gyroscopic term; the orientation is only reported.
        Eigen::Quaterniond& q = data_.orientation[b];
        data_.angular_velocity[b] += 0.5 * dt * laid_out_.body_inverse_inertia[b].x() * data_.torque[b];
        const double angle = data_.angular_velocity[b].norm() * dt;
        if (angle > 0.0)
          q = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, data_.angular_velocity[b].normalized())) * q).normalized();
      } else if (!splitting) {
        paper_euler_rotation(data_.orientation[b], data_.body_angular_velocity[b], laid_out_.body_inertia[b],
                             data_.torque[b], dt);
        data_.rotation[b] = data_.orientation[b].toRotationMatrix();
        data_.angular_velocity[b] = data_.rotation[b] * data_.body_angular_velocity[b];  // Eq. 12
      }
    }
    if constexpr (kClumps) {
      if (splitting) kick_and_turn_clumps(clump_arrays(first), end - first, dt);
    }
    for (std::int64_t b = first; b < end; ++b) {
      const std::int32_t first_sphere = laid_out_.body_first_sphere[b];
      for (std::int32_t s = first_sphere; s < first_sphere + laid_out_.body_sphere_count[b]; ++s) {
        data_.sphere_position[s] = placed_sphere<kClumps>(laid_out_, data_, b, s);
        const double move_squared = (data_.sphere_position[s] - data_.sphere_position_at_build[s]).squaredNorm();
        if (move_squared > largest[1]) {
          largest[1] = std::min(move_squared, largest[0]);
          largest[0] = std::max(move_squared, largest[0]);
        }
      }
    }
  }
  add_share_time(data_.drift_shares, start);
  ThreadPartials& partials = partials_of_this_thread(data_);
  partials.largest_move_squared[0] = largest[0];
  partials.largest_move_squared[1] = largest[1];
  // Every thread's spheres and moves (and the walls) before the neighbour check reads them.
#pragma omp barrier
}

ClumpRotationArrays DemEngine::clump_arrays(std::int64_t first) {
  const auto f = static_cast<std::size_t>(first);
  return {&data_.orientation[f], &data_.rotation[f],     &data_.body_angular_velocity[f],     &data_.angular_velocity[f],
          &data_.torque[f],      &laid_out_.body_inertia[f], &laid_out_.body_inverse_inertia[f]};
}

inline void DemEngine::show_body(std::size_t slot) const {
  const auto input = static_cast<std::size_t>(data_.body_id[slot]);
  shown_position_[input] = data_.position[slot];
  shown_orientation_[input] = data_.orientation[slot];
  shown_velocity_[input] = data_.velocity[slot];
  shown_angular_velocity_[input] = data_.angular_velocity[slot];
}

// Stages 3 (the gather) and 4 in one pass: each body sums its slots, then takes the second half
// kick; finds the first body that ran away.
void DemEngine::gather_and_kick() {
  const double dt = laid_out_.time_step;
  const std::int64_t body_count = laid_out_.body_count();
  const bool clumps = laid_out_.features.clumps;
  const bool splitting = laid_out_.rotation_scheme == scene::RotationScheme::splitting;
  std::int64_t failed_body = body_count;
  const double start = omp_get_wtime();
  const TeamShares::Range share = share_of_this_thread(data_.body_shares, body_count);
  // Batches of kRotationBatch bodies, whose clumps take their angular kick together (kick_clumps:
  // the same arithmetic per body, in SIMD lanes).
  for (std::int64_t first = share.begin; first < share.end; first += kRotationBatch) {
    const std::int64_t end = std::min(first + kRotationBatch, share.end);
    for (std::int64_t b = first; b < end; ++b) {
      gather_body_force(laid_out_, data_, b);
      data_.velocity[b] += 0.5 * dt * laid_out_.body_inverse_mass[b] * data_.force[b];
      if (!clumps) data_.angular_velocity[b] += 0.5 * dt * laid_out_.body_inverse_inertia[b].x() * data_.torque[b];
    }
    if (clumps && splitting) kick_clumps(clump_arrays(first), end - first, dt);
    for (std::int64_t b = first; b < end; ++b) {
      // A body that crosses its smallest sphere's radius in one step has run away.
      const double travel = data_.velocity[b].norm() * dt;
      if (!(travel < sphere_radius_now(laid_out_, data_, laid_out_.body_smallest_sphere[b])) ||
          !std::isfinite(data_.angular_velocity[b].squaredNorm()))
        failed_body = std::min<std::int64_t>(failed_body, data_.body_id[b]);  // the first in input order
      if (show_bodies_) show_body(static_cast<std::size_t>(b));
    }
  }
  add_share_time(data_.body_shares, start);
  partials_of_this_thread(data_).failed_body = failed_body;
}

// After a step: its first fault (a non-finite or runaway body, an overlap beyond the bound), if any.
protocol::StepFaults DemEngine::faults() const {
  const double dt = laid_out_.time_step;
  protocol::StepFaults faults;
  faults.step = data_.steps;
  std::int64_t failed_body = laid_out_.body_count();
  for (const ThreadPartials& partials : data_.thread_partials) failed_body = std::min(failed_body, partials.failed_body);
  if (failed_body < laid_out_.body_count()) {
    const std::int32_t slot = data_.body_slot[failed_body];
    const bool finite = std::isfinite(data_.velocity[slot].squaredNorm()) &&
                        std::isfinite(data_.angular_velocity[slot].squaredNorm());
    (finite ? faults.runaway : faults.non_finite) = true;
    faults.body = failed_body;
    std::ostringstream what;
    what << "body " << failed_body << " has velocity (" << data_.velocity[slot].transpose()
         << ") m/s, angular velocity (" << data_.angular_velocity[slot].transpose()
         << ") rad/s: NaN or runaway (moves more than its radius in one step of " << dt << " s)";
    faults.message = failure_message(data_.steps, what.str());
    return faults;
  }
  if (data_.max_overlap_ratio >= 1.0) {
    // Spheres and bodies by their input index, the first in input order.
    auto sphere = [&](std::int32_t s) { return data_.sphere_id[s]; };
    auto body = [&](std::int32_t s) { return data_.body_id[laid_out_.sphere_body[s]]; };
    for (const std::int32_t p : touching_pairs_in_input_order(data_)) {
      const ContactSlot& slot = data_.pairs[p];
      ContactGeometry geometry;
      if (!pair_contact_geometry(laid_out_, data_, data_.sphere_position, slot.a, slot.b, geometry) ||
          geometry.overlap_ratio() < 1.0)
        continue;
      std::ostringstream what;
      what << "contact of sphere " << sphere(slot.a) << " (body " << body(slot.a) << ") and sphere " << sphere(slot.b)
           << " (body " << body(slot.b) << ") overlaps by " << geometry.overlap_ratio()
           << " of the smaller radius (bound 1)";
      faults.overlap_beyond_bound = true;
      faults.body = body(slot.a);
      faults.message = failure_message(data_.steps, what.str());
      return faults;
    }
    for (const std::int32_t c : data_.wall_sum_order) {
      const ContactSlot& slot = data_.wall_contacts[c];
      ContactGeometry geometry;
      if (!data_.wall_contact_touching[c] ||
          !wall_contact_geometry(laid_out_, data_, data_.sphere_position, slot.a, slot.b, geometry) ||
          geometry.overlap_ratio() < 1.0)
        continue;
      std::ostringstream what;
      what << "contact of sphere " << sphere(slot.b) << " (body " << body(slot.b) << ") with wall " << slot.a
           << " overlaps by " << geometry.overlap_ratio() << " of the radius (bound 1)";
      faults.overlap_beyond_bound = true;
      faults.body = body(slot.b);
      faults.message = failure_message(data_.steps, what.str());
      return faults;
    }
  }
  return faults;
}

// `run.count` steps, called by every thread of the step's team in one parallel region for all
// of them (or by one thread outside any region, step()). The stages share out their loops, and
// the serial parts (the rebuild check, a rebuild's layout, first part and joins; the wall sums,
// statistics and checks) run in `omp single` blocks; a rebuild's candidate search and finish are
// shared out. Barriers per step (5): the drift with the sphere placement, the rebuild check's
// single, the forces' (all_forces), the gather with the kick, the closing single; a rebuild adds
// eight (its first part, its search, and the six parts of its finish). The drift, the pair loop
// and the gather share their work by the threads' times (team_shares.h), so that a barrier waits
// little for its last thread.
void DemEngine::run_steps(TeamRun& run) {
#pragma omp single
  {
    // The runtime may give fewer threads than asked: the partials follow the actual team.
    team_size_ = omp_get_num_threads();
    data_.thread_partials.assign(static_cast<std::size_t>(team_size_), ThreadPartials{});
    // The shares a team found are kept from one call to the next (the protocol steps in runs).
    for (TeamShares* shares : loop_shares(data_))
      if (shares->team() != team_size_) shares->reset(team_size_);
  }
  for (std::int64_t i = 0; i < run.count; ++i) {
    if (laid_out_.features.clumps)
      kick_drift<true>();
    else
      kick_drift<false>();
#pragma omp single
    {
      double largest[2] = {0.0, 0.0};  // the two largest moves over all threads' two largest
      for (const ThreadPartials& partials : data_.thread_partials)
        for (const double move_squared : partials.largest_move_squared)
          if (move_squared > largest[1]) {
            largest[1] = std::min(move_squared, largest[0]);
            largest[0] = std::max(move_squared, largest[0]);
          }
      run.rebuild_now = neighbour_rebuild_due(laid_out_, data_, std::sqrt(largest[0]), std::sqrt(largest[1]));
    }
    if (run.rebuild_now) rebuild_neighbour_lists();  // the same for every thread: set before the barrier
    force_stage_(laid_out_, data_);
    gather_and_kick();
#pragma omp barrier
#pragma omp single
    {
      combine_statistics(data_);
      for (TeamShares* shares : loop_shares(data_)) shares->end_step();
      if (laid_out_.features.walls) sum_wall_forces(data_);
      run.faults = faults();
      ++data_.steps;
      data_.time = static_cast<double>(data_.steps) * laid_out_.time_step;
      if (show_bodies_) shown_step_ = data_.steps;  // the kick copied every body
      run.stop = run.faults.any();
      // An exception must not leave an OpenMP region (std::terminate): the hook's is kept and
      // rethrown once the team has stopped.
      if (!run.stop && run.hook) {
        try {
          run.stop = !run.hook->after_step(*this);
        } catch (...) {
          run.hook_error = std::current_exception();
          run.stop = true;
        }
      }
      show_bodies_ = bodies_asked_;
      bodies_asked_ = false;
    }
    if (run.stop) break;
  }
}

protocol::StepFaults DemEngine::step(std::int64_t count, protocol::StepHook* hook) {
  // The threads asked of the runtime: the requested count, or 1 for a scene too small to share out.
  const int team = laid_out_.sphere_count() > kParallelMinimum ? threads_ : 1;
  TeamRun run;
  run.count = count;
  run.hook = hook;
  in_step_ = true;
  show_bodies_ = bodies_asked_;  // asked since the last step began: the kick keeps them shown
  bodies_asked_ = false;
  // One thread steps outside any parallel region: a team of one would still pay libgomp's barrier,
  // a futex call each (5 a step, 4 % of the settled pour's step), where orphaned barriers cost
  // nothing. Both ways run the same code.
  if (team > 1) {
#pragma omp parallel num_threads(team)
    run_steps(run);
  } else {
    run_steps(run);
  }
  in_step_ = false;
  if (run.hook_error) std::rethrow_exception(run.hook_error);
  return run.faults;
}

protocol::BodyStateView DemEngine::bodies() const {
  bodies_asked_ = true;
  if (shown_step_ != data_.steps) {
    const auto body_count = data_.body_slot.size();
    shown_position_.resize(body_count);
    shown_orientation_.resize(body_count);
    shown_velocity_.resize(body_count);
    shown_angular_velocity_.resize(body_count);
    for (std::size_t b = 0; b < body_count; ++b) show_body(b);
    shown_step_ = data_.steps;
  }
  return {shown_position_, shown_orientation_, shown_velocity_, shown_angular_velocity_};
}

protocol::ContactStatistics DemEngine::contact_statistics() const {
  return {data_.contact_count, data_.particle_contact_count, data_.max_overlap_ratio};
}

void DemEngine::collect_overlap_ratios(std::vector<double>& ratios) const {
  ContactGeometry geometry;
  for (std::size_t p = 0; p < data_.pairs.size(); ++p)
    if (pair_in_contact(data_, static_cast<std::int64_t>(p)) &&
        pair_contact_geometry(laid_out_, data_, data_.sphere_position, data_.pairs[p].a, data_.pairs[p].b, geometry))
      ratios.push_back(geometry.overlap_ratio());
  for (std::size_t c = 0; c < data_.wall_contacts.size(); ++c)
    if (data_.wall_contact_touching[c] &&
        wall_contact_geometry(laid_out_, data_, data_.sphere_position, data_.wall_contacts[c].a,
                              data_.wall_contacts[c].b, geometry))
      ratios.push_back(geometry.overlap_ratio());
}

void DemEngine::collect_spheres(std::vector<protocol::SphereView>& spheres) const {
  for (const std::int32_t s : data_.sphere_slot)
    spheres.push_back(
        {data_.sphere_position[s], sphere_radius_now(laid_out_, data_, s), data_.body_id[laid_out_.sphere_body[s]]});
}

void DemEngine::collect_contacts(std::vector<protocol::ContactView>& contacts) const {
  auto body = [&](std::int32_t s) { return data_.body_id[laid_out_.sphere_body[s]]; };  // input index
  for (const std::int32_t p : touching_pairs_in_input_order(data_)) {
    const ContactSlot& slot = data_.pairs[p];
    const Eigen::Vector3d normal = (data_.sphere_position[slot.b] - data_.sphere_position[slot.a]).normalized();
    contacts.push_back({data_.sphere_position[slot.a], data_.sphere_position[slot.b], pair_output(data_, p).force.dot(normal),
                        body(slot.a), body(slot.b)});
  }
  for (const std::int32_t c : data_.wall_sum_order) {
    if (!data_.wall_contact_touching[c]) continue;
    const ContactSlot& slot = data_.wall_contacts[c];
    const Eigen::Vector3d& force = data_.wall_contact_force[c];
    const double radius = sphere_radius_now(laid_out_, data_, slot.b);
    const Eigen::Vector3d& centre = data_.sphere_position[slot.b];
    // The wall's normal at the contact: along the force's normal part, from the geometry.
    WallProximity proximity;
    wall_proximity(laid_out_.wall_geometry[slot.a], centre - data_.wall_point[slot.a], 2.0 * radius, proximity);
    contacts.push_back({centre, centre - proximity.distance * proximity.normal, force.dot(proximity.normal),
                        body(slot.b), protocol::kWallBody});
  }
}

double DemEngine::elastic_energy() const {
  double energy = 0.0;
  // The overlap as the force loop had it, through its ratio to the smaller radius (as the slots
  // stored it when they did: the same sum, bit for bit).
  auto add = [&](const ContactParameters& parameters, const ContactGeometry& geometry) {
    ContactKinematics k{};
    k.smaller_radius = geometry.smaller_radius;
    k.effective_radius = geometry.effective_radius;
    k.overlap = geometry.overlap_ratio() * k.smaller_radius;
    energy += laid_out_.contact_law == scene::ContactLaw::hertz_mindlin
                  ? normal_elastic_energy<scene::ContactLaw::hertz_mindlin>(parameters, k, laid_out_.reference_overlap)
                  : normal_elastic_energy<scene::ContactLaw::linear>(parameters, k, laid_out_.reference_overlap);
  };
  // Summed in input order, as the input layout's slots were.
  ContactGeometry geometry;
  for (const std::int32_t p : touching_pairs_in_input_order(data_)) {
    const ContactSlot& slot = data_.pairs[p];
    if (!pair_contact_geometry(laid_out_, data_, data_.sphere_position, slot.a, slot.b, geometry)) continue;
    add(laid_out_.contacts(laid_out_.sphere_material[slot.a], laid_out_.sphere_material[slot.b]), geometry);
  }
  for (const std::int32_t c : data_.wall_sum_order) {
    const ContactSlot& slot = data_.wall_contacts[c];
    if (data_.wall_contact_touching[c] &&
        wall_contact_geometry(laid_out_, data_, data_.sphere_position, slot.a, slot.b, geometry))
      add(laid_out_.contacts(laid_out_.wall_material[slot.a], laid_out_.sphere_material[slot.b]), geometry);
  }
  return energy;
}

}  // namespace shearbox::dem
