#include "dem/dem_engine.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dem/contact_law.h"
#include "dem/neighbour_list.h"
#include "dem/rigid_body_integrator.h"

namespace shearbox::dem {
namespace {

// Loops shorter than this run on one thread: waking a team costs more than it saves. The
// results do not depend on it (every slot is computed alike; sums are gathered in a fixed order).
constexpr std::int64_t kParallelMinimum = 512;

// ---- stage 3: forces, specialised on the contact law and friction, chosen once. ----

template <scene::ContactLaw kLaw, bool kFriction>
void pair_forces(const DemModel& model, DemData& data, int threads) {
  const double dt = model.time_step;
  const auto pair_count = static_cast<std::int64_t>(data.pairs.size());
  std::int64_t contacts = 0;
  double max_ratio = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) if (pair_count > kParallelMinimum) \
    reduction(+ : contacts) reduction(max : max_ratio)
  for (std::int64_t p = 0; p < pair_count; ++p) {
    ContactSlot& slot = data.pairs[p];
    const Eigen::Vector3d between = data.sphere_position[slot.b] - data.sphere_position[slot.a];
    const double radius_a = model.sphere_radius[slot.a];
    const double radius_b = model.sphere_radius[slot.b];
    const double reach = radius_a + radius_b;
    const double distance_squared = between.squaredNorm();
    if (distance_squared >= reach * reach) {
      slot.touching = false;
      if constexpr (kFriction) slot.tangential_spring.setZero();
      continue;
    }
    const double distance = std::sqrt(distance_squared);
    ContactKinematics k;
    k.normal = between / distance;
    k.overlap = reach - distance;
    k.effective_radius = radius_a * radius_b / reach;
    k.smaller_radius = std::min(radius_a, radius_b);
    const std::int32_t body_a = model.sphere_body[slot.a];
    const std::int32_t body_b = model.sphere_body[slot.b];
    k.effective_mass = 1.0 / (model.body_inverse_mass[body_a] + model.body_inverse_mass[body_b]);
    slot.point = data.sphere_position[slot.a] + (radius_a - 0.5 * k.overlap) * k.normal;
    k.relative_velocity = data.velocity[body_b] - data.velocity[body_a] +
                          data.angular_velocity[body_b].cross(slot.point - data.position[body_b]) -
                          data.angular_velocity[body_a].cross(slot.point - data.position[body_a]);
    const ContactParameters& parameters =
        model.contacts(model.sphere_material[slot.a], model.sphere_material[slot.b]);
    slot.force = contact_force<kLaw, kFriction>(parameters, k, dt, model.reference_overlap, slot.tangential_spring);
    slot.touching = true;
    slot.overlap_ratio = k.overlap / k.smaller_radius;
    ++contacts;
    max_ratio = std::max(max_ratio, slot.overlap_ratio);
  }
  data.contact_count = contacts;
  data.particle_contact_count = contacts;
  data.max_overlap_ratio = max_ratio;
}

template <scene::ContactLaw kLaw, bool kFriction>
void wall_forces(const DemModel& model, DemData& data, int threads) {
  const double dt = model.time_step;
  const auto slot_count = static_cast<std::int64_t>(data.wall_contacts.size());
  std::int64_t contacts = 0;
  double max_ratio = data.max_overlap_ratio;
#pragma omp parallel for schedule(static) num_threads(threads) if (slot_count > kParallelMinimum) \
    reduction(+ : contacts) reduction(max : max_ratio)
  for (std::int64_t c = 0; c < slot_count; ++c) {
    ContactSlot& slot = data.wall_contacts[c];
    const std::int32_t sphere = slot.b;
    const std::int32_t wall = slot.a;
    const double radius = model.sphere_radius[sphere];
    WallProximity proximity;
    if (!wall_proximity(model.wall_geometry[wall], data.sphere_position[sphere] - data.wall_point[wall], radius,
                        proximity)) {
      slot.touching = false;
      if constexpr (kFriction) slot.tangential_spring.setZero();
      continue;
    }
    ContactKinematics k;
    k.normal = proximity.normal;
    k.overlap = radius - proximity.distance;
    k.effective_radius = radius;
    k.smaller_radius = radius;
    const std::int32_t body = model.sphere_body[sphere];
    k.effective_mass = model.body_mass[body];
    slot.point = data.sphere_position[sphere] - (radius - 0.5 * k.overlap) * k.normal;
    k.relative_velocity = data.velocity[body] + data.angular_velocity[body].cross(slot.point - data.position[body]) -
                          data.wall_velocity[wall];
    const ContactParameters& parameters = model.contacts(model.wall_material[wall], model.sphere_material[sphere]);
    slot.force = contact_force<kLaw, kFriction>(parameters, k, dt, model.reference_overlap, slot.tangential_spring);
    slot.touching = true;
    slot.overlap_ratio = k.overlap / radius;
    ++contacts;
    max_ratio = std::max(max_ratio, slot.overlap_ratio);
  }
  data.contact_count += contacts;
  data.max_overlap_ratio = max_ratio;
  // Serial, in slot order: the same sum for any thread count.
  for (auto& f : data.wall_force) f.setZero();
  for (const auto& slot : data.wall_contacts)
    if (slot.touching) data.wall_force[slot.a] -= slot.force;
}

// Every body sums the slots of its spheres in CSR order (fixed whatever the threads).
void gather_body_forces(const DemModel& model, DemData& data, int threads) {
  const std::int64_t body_count = model.body_count();
#pragma omp parallel for schedule(static) num_threads(threads) if (body_count > kParallelMinimum)
  for (std::int64_t b = 0; b < body_count; ++b) {
    Eigen::Vector3d force = model.body_mass[b] * model.gravity + data.external_force[b];
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    const Eigen::Vector3d& centre = data.position[b];
    const std::int32_t first = model.body_first_sphere[b];
    for (std::int32_t s = first; s < first + model.body_sphere_count[b]; ++s) {
      for (std::int32_t e = data.sphere_pair_start[s]; e < data.sphere_pair_start[s + 1]; ++e) {
        const std::int32_t entry = data.sphere_pair_entries[e];
        const ContactSlot& slot = data.pairs[entry >= 0 ? entry : ~entry];
        if (!slot.touching) continue;
        const Eigen::Vector3d f = entry >= 0 ? slot.force : Eigen::Vector3d(-slot.force);
        force += f;
        torque += (slot.point - centre).cross(f);
      }
      for (std::int32_t c = data.sphere_wall_start[s]; c < data.sphere_wall_start[s + 1]; ++c) {
        const ContactSlot& slot = data.wall_contacts[c];
        if (!slot.touching) continue;
        force += slot.force;
        torque += (slot.point - centre).cross(slot.force);
      }
    }
    data.force[b] = force;
    data.torque[b] = torque;
  }
}

template <scene::ContactLaw kLaw, bool kFriction>
void all_forces(const DemModel& model, DemData& data, int threads) {
  pair_forces<kLaw, kFriction>(model, data, threads);
  if (model.features.walls) wall_forces<kLaw, kFriction>(model, data, threads);
  gather_body_forces(model, data, threads);
}

using ForceStage = void (*)(const DemModel&, DemData&, int);

// Without friction no tangential spring is kept; clumps differ from spheres only in stages 1 and 4.
ForceStage force_stage(const DemModel& model) {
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
  model_.contact_law = numerics.contact_law;
  model_.rotation_scheme = numerics.rotation_scheme;
  model_.reference_overlap = numerics.reference_overlap;
  model_.gravity = world.gravity;
  model_.contacts = ContactTable(world.materials, world.interactions, numerics.contact_law);

  for (const auto& body : world.bodies) {
    const auto body_index = static_cast<std::int32_t>(model_.body_mass.size());
    model_.body_first_sphere.push_back(static_cast<std::int32_t>(model_.sphere_radius.size()));
    model_.body_sphere_count.push_back(static_cast<std::int32_t>(body.sphere_radii.size()));
    model_.body_mass.push_back(body.mass);
    model_.body_inverse_mass.push_back(1.0 / body.mass);
    model_.body_inertia.push_back(body.principal_moments);
    model_.body_inverse_inertia.push_back(body.principal_moments.cwiseInverse());
    for (std::size_t s = 0; s < body.sphere_radii.size(); ++s) {
      model_.sphere_body.push_back(body_index);
      model_.sphere_offset.push_back(body.sphere_offsets[s]);
      model_.sphere_radius.push_back(body.sphere_radii[s]);
      model_.sphere_material.push_back(body.material);
    }
    if (body.sphere_radii.size() > 1) model_.features.clumps = true;
    data_.position.push_back(body.position);
    data_.orientation.push_back(body.orientation.normalized());
    data_.velocity.push_back(body.velocity);
    data_.angular_velocity.push_back(body.angular_velocity);
  }
  for (const auto& wall : world.walls) {
    const Eigen::Vector3d normal = wall.normal.normalized();
    model_.wall_geometry.push_back({wall.shape, normal, wall.axis_u, normal.cross(wall.axis_u), wall.half_length_u,
                                    wall.half_length_v});
    model_.wall_material.push_back(wall.material);
    data_.wall_point.push_back(wall.point);
    data_.wall_velocity.push_back(wall.velocity);
  }
  model_.features.friction = model_.contacts.any_friction();
  model_.features.walls = !world.walls.empty();
  model_.skin = numerics.neighbour_skin *
                *std::min_element(model_.sphere_radius.begin(), model_.sphere_radius.end());

  defined_radius_ = model_.sphere_radius;
  defined_offset_ = model_.sphere_offset;
  critical_step_ = critical_time_step(model_, world.materials);
  if (numerics.time_step) {
    model_.time_step = *numerics.time_step;
    if (model_.time_step > critical_step_.limit && !numerics.force_time_step) {
      std::ostringstream message;
      message.precision(4);
      message << "/numerics/dem/time_step: " << model_.time_step << " s is above the stability limit "
              << critical_step_.limit << " s (README \"Time step\"); lower it, use time_step_fraction, "
              << "or set /numerics/dem/force_time_step to true";
      throw std::invalid_argument(message.str());
    }
  } else {
    model_.time_step = numerics.time_step_fraction.value_or(0.1) * critical_step_.limit;
  }
  threads_ = numerics.threads > 0 ? numerics.threads : omp_get_max_threads();

  const auto body_count = world.bodies.size();
  data_.force.assign(body_count, Eigen::Vector3d::Zero());
  data_.torque.assign(body_count, Eigen::Vector3d::Zero());
  data_.external_force.assign(body_count, Eigen::Vector3d::Zero());
  data_.sphere_position.resize(model_.sphere_radius.size());
  data_.wall_force.assign(world.walls.size(), Eigen::Vector3d::Zero());
  update_sphere_positions();
  build_neighbour_lists(model_, data_);
  compute_forces();
}

void DemEngine::set_size_scale(double factor) {
  for (std::size_t s = 0; s < defined_radius_.size(); ++s) {
    model_.sphere_radius[s] = defined_radius_[s] * factor;
    model_.sphere_offset[s] = defined_offset_[s] * factor;
  }
  update_sphere_positions();
}

void DemEngine::compute_forces() { force_stage(model_)(model_, data_, threads_); }

void DemEngine::update_sphere_positions() {
  const std::int64_t sphere_count = model_.sphere_count();
  if (!model_.features.clumps) {
    for (std::int64_t s = 0; s < sphere_count; ++s) data_.sphere_position[s] = data_.position[model_.sphere_body[s]];
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads_) if (sphere_count > kParallelMinimum)
  for (std::int64_t s = 0; s < sphere_count; ++s) {
    const std::int32_t b = model_.sphere_body[s];
    data_.sphere_position[s] = data_.position[b] + data_.orientation[b] * model_.sphere_offset[s];
  }
}

// Stage 1: the first half kick and the drift.
void DemEngine::kick_drift() {
  const double dt = model_.time_step;
  const std::int64_t body_count = model_.body_count();
  const bool clumps = model_.features.clumps;
  const bool splitting = model_.rotation_scheme == scene::RotationScheme::splitting;
#pragma omp parallel for schedule(static) num_threads(threads_) if (body_count > kParallelMinimum)
  for (std::int64_t b = 0; b < body_count; ++b) {
    data_.velocity[b] += 0.5 * dt * model_.body_inverse_mass[b] * data_.force[b];
    data_.position[b] += dt * data_.velocity[b];
    Eigen::Quaterniond& q = data_.orientation[b];
    const Eigen::Vector3d& inertia = model_.body_inertia[b];
    if (!clumps) {
      // A sphere: isotropic, no gyroscopic term; the orientation is only reported.
      data_.angular_velocity[b] += 0.5 * dt * model_.body_inverse_inertia[b].x() * data_.torque[b];
      const double angle = data_.angular_velocity[b].norm() * dt;
      if (angle > 0.0)
        q = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, data_.angular_velocity[b].normalized())) * q).normalized();
    } else if (splitting) {
      Eigen::Vector3d momentum = inertia.cwiseProduct(q.conjugate() * data_.angular_velocity[b]) +
                                 0.5 * dt * (q.conjugate() * data_.torque[b]);
      rotate_free_body(q, momentum, inertia, dt);
      data_.angular_velocity[b] = q * model_.body_inverse_inertia[b].cwiseProduct(momentum);
    } else {
      Eigen::Vector3d body_angular_velocity = q.conjugate() * data_.angular_velocity[b];
      paper_euler_rotation(q, body_angular_velocity, inertia, data_.torque[b], dt);
      data_.angular_velocity[b] = q * body_angular_velocity;  // Eq. 12
    }
  }
  for (std::size_t w = 0; w < data_.wall_point.size(); ++w) data_.wall_point[w] += dt * data_.wall_velocity[w];
  update_sphere_positions();
}

// Stage 4: the second half kick, and the checks.
void DemEngine::kick() {
  const double dt = model_.time_step;
  const std::int64_t body_count = model_.body_count();
  const bool clumps = model_.features.clumps;
  const bool splitting = model_.rotation_scheme == scene::RotationScheme::splitting;
  std::int64_t failed_body = body_count;
#pragma omp parallel for schedule(static) num_threads(threads_) if (body_count > kParallelMinimum) \
    reduction(min : failed_body)
  for (std::int64_t b = 0; b < body_count; ++b) {
    data_.velocity[b] += 0.5 * dt * model_.body_inverse_mass[b] * data_.force[b];
    if (!clumps) {
      data_.angular_velocity[b] += 0.5 * dt * model_.body_inverse_inertia[b].x() * data_.torque[b];
    } else if (splitting) {
      const Eigen::Quaterniond& q = data_.orientation[b];
      const Eigen::Vector3d momentum = model_.body_inertia[b].cwiseProduct(q.conjugate() * data_.angular_velocity[b]) +
                                       0.5 * dt * (q.conjugate() * data_.torque[b]);
      data_.angular_velocity[b] = q * model_.body_inverse_inertia[b].cwiseProduct(momentum);
    }
    // A body that crosses its smallest sphere's radius in one step has run away.
    const double travel = data_.velocity[b].norm() * dt;
    if (!(travel < model_.sphere_radius[model_.body_first_sphere[b]]) ||
        !std::isfinite(data_.angular_velocity[b].squaredNorm()))
      failed_body = std::min(failed_body, b);
  }
  if (failed_body < body_count) {
    std::ostringstream what;
    what << "body " << failed_body << " has velocity (" << data_.velocity[failed_body].transpose()
         << ") m/s, angular velocity (" << data_.angular_velocity[failed_body].transpose()
         << ") rad/s: NaN or runaway (moves more than its radius in one step of " << dt << " s)";
    throw protocol::NumericalFailure(failure_message(data_.steps, what.str()));
  }
  if (data_.max_overlap_ratio >= 1.0) {
    for (const auto& slot : data_.pairs)
      if (slot.touching && slot.overlap_ratio >= 1.0) {
        std::ostringstream what;
        what << "contact of sphere " << slot.a << " (body " << model_.sphere_body[slot.a] << ") and sphere "
             << slot.b << " (body " << model_.sphere_body[slot.b] << ") overlaps by " << slot.overlap_ratio
             << " of the smaller radius (bound 1)";
        throw protocol::NumericalFailure(failure_message(data_.steps, what.str()));
      }
    for (const auto& slot : data_.wall_contacts)
      if (slot.touching && slot.overlap_ratio >= 1.0) {
        std::ostringstream what;
        what << "contact of sphere " << slot.b << " (body " << model_.sphere_body[slot.b] << ") with wall "
             << slot.a << " overlaps by " << slot.overlap_ratio << " of the radius (bound 1)";
        throw protocol::NumericalFailure(failure_message(data_.steps, what.str()));
      }
  }
}

void DemEngine::step(std::int64_t count) {
  for (std::int64_t i = 0; i < count; ++i) {
    kick_drift();
    if (neighbour_lists_expired(model_, data_)) build_neighbour_lists(model_, data_);
    compute_forces();
    kick();
    ++data_.steps;
    data_.time = static_cast<double>(data_.steps) * model_.time_step;
  }
}

protocol::BodyStateView DemEngine::bodies() const {
  return {data_.position, data_.orientation, data_.velocity, data_.angular_velocity};
}

protocol::ContactStatistics DemEngine::contact_statistics() const {
  return {data_.contact_count, data_.particle_contact_count, data_.max_overlap_ratio};
}

void DemEngine::collect_overlap_ratios(std::vector<double>& ratios) const {
  for (const auto& slot : data_.pairs)
    if (slot.touching) ratios.push_back(slot.overlap_ratio);
  for (const auto& slot : data_.wall_contacts)
    if (slot.touching) ratios.push_back(slot.overlap_ratio);
}

double DemEngine::elastic_energy() const {
  double energy = 0.0;
  auto add = [&](const ContactParameters& parameters, double radius_a, double radius_b, double overlap_ratio,
                 bool with_wall) {
    ContactKinematics k{};
    k.smaller_radius = with_wall ? radius_b : std::min(radius_a, radius_b);
    k.effective_radius = with_wall ? radius_b : radius_a * radius_b / (radius_a + radius_b);
    k.overlap = overlap_ratio * k.smaller_radius;
    energy += model_.contact_law == scene::ContactLaw::hertz_mindlin
                  ? normal_elastic_energy<scene::ContactLaw::hertz_mindlin>(parameters, k, model_.reference_overlap)
                  : normal_elastic_energy<scene::ContactLaw::linear>(parameters, k, model_.reference_overlap);
  };
  for (const auto& slot : data_.pairs)
    if (slot.touching)
      add(model_.contacts(model_.sphere_material[slot.a], model_.sphere_material[slot.b]),
          model_.sphere_radius[slot.a], model_.sphere_radius[slot.b], slot.overlap_ratio, false);
  for (const auto& slot : data_.wall_contacts)
    if (slot.touching)
      add(model_.contacts(model_.wall_material[slot.a], model_.sphere_material[slot.b]), 0.0,
          model_.sphere_radius[slot.b], slot.overlap_ratio, true);
  return energy;
}

}  // namespace shearbox::dem
