// The contact laws, evaluated for one contact. Inline: they sit in the force loop.
//
// Hertz-Mindlin (default):
//   normal      F_n = 4/3 E* sqrt(R*) d^(3/2) - eta sqrt(m* S_n) v_n,  S_n = 2 E* sqrt(R* d)
//   tangential  F_t = -k_t xi - eta sqrt(m* k_t) v_t,  k_t = 8 G* sqrt(R* d) (Mindlin, no slip)
// Linear spring-dashpot (option): the Hertz tangent stiffness at the reference overlap
// d_ref = reference_overlap * (smaller radius), k_n = 2 E* sqrt(R* d_ref), and the Mindlin ratio
// k_t / k_n = 4 G* / E* that Hertz-Mindlin has at every overlap.
// Both: the normal force is clipped at zero (no attraction); the Coulomb cap |F_t| <= mu F_n, and
// while sliding the spring xi is reset to -F_t / k_t. xi lives in the tangent plane: each step it
// is projected onto the current plane, keeping its length, then grows by v_t dt.
// d is the overlap, v_n, v_t the normal and tangential parts of the velocity of side b relative
// to side a at the contact point, the normal pointing from a to b; the force returned acts on b.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/contact_parameters.h"
#include "dem/contact_geometry.h"
#include "scene/scene_spec.h"

namespace shearbox::dem {

struct ContactKinematics {
  Eigen::Vector3d normal;             // unit, from side a to side b
  double overlap;                     // m, > 0
  double effective_radius;            // R*, m
  double smaller_radius;              // m
  double effective_mass;              // m*, kg
  Eigen::Vector3d relative_velocity;  // m/s, of b relative to a at the contact point
};

// What the law reads of a contact: its geometry (normal from side a to side b), the effective
// mass, and the velocity of side b relative to side a at the contact point.
[[gnu::always_inline]] inline ContactKinematics contact_kinematics(const ContactGeometry& geometry,
                                                                   double effective_mass,
                                                                   const Eigen::Vector3d& relative_velocity) {
  return {geometry.normal,         geometry.overlap, geometry.effective_radius,
          geometry.smaller_radius, effective_mass,   relative_velocity};
}

// The force on side b. `spring` is the contact's xi, updated in place: with friction; without,
// the scene holds no springs and it is null.
template <scene::ContactLaw kLaw, bool kFriction>
[[gnu::always_inline]] inline Eigen::Vector3d contact_force(const ContactParameters& parameters,
                                                            const ContactKinematics& k, double time_step,
                                                            double reference_overlap,
                                                            Eigen::Vector3d* spring) {
  double elastic_force;
  double normal_stiffness;  // S_n, tangent stiffness, N/m
  if constexpr (kLaw == scene::ContactLaw::hertz_mindlin) {
    normal_stiffness = core::hertz_normal_stiffness(parameters.effective_modulus, k.effective_radius, k.overlap);
    elastic_force = normal_stiffness * k.overlap * (2.0 / 3.0);
  } else {
    normal_stiffness =
        core::linear_normal_stiffness(parameters.effective_modulus, k.effective_radius, reference_overlap, k.smaller_radius);
    elastic_force = normal_stiffness * k.overlap;
  }
  const double normal_speed = k.relative_velocity.dot(k.normal);
  const double normal_damping = parameters.damping * std::sqrt(k.effective_mass * normal_stiffness);
  const double normal_force = std::max(elastic_force - normal_damping * normal_speed, 0.0);
  Eigen::Vector3d force = normal_force * k.normal;
  if constexpr (kFriction) {
    // Mindlin: k_t = 8 G* sqrt(R* d) = S_n * 4 G* / E*; its damping eta sqrt(m* k_t).
    const double tangential_stiffness = normal_stiffness * parameters.tangential_ratio;
    const double tangential_damping = normal_damping * parameters.sqrt_tangential_ratio;
    const Eigen::Vector3d tangential_velocity = k.relative_velocity - normal_speed * k.normal;
    Eigen::Vector3d& tangential_spring = *spring;
    // Rotate the spring into the current tangent plane, keeping its length.
    const double length_before_squared = tangential_spring.squaredNorm();
    if (length_before_squared > 0.0) {
      tangential_spring -= tangential_spring.dot(k.normal) * k.normal;
      const double length_after_squared = tangential_spring.squaredNorm();
      if (length_after_squared > 0.0) tangential_spring *= std::sqrt(length_before_squared / length_after_squared);
    }
    tangential_spring += tangential_velocity * time_step;
    Eigen::Vector3d tangential_force =
        -tangential_stiffness * tangential_spring - tangential_damping * tangential_velocity;
    const double cap = parameters.friction * normal_force;
    const double tangential_magnitude_squared = tangential_force.squaredNorm();
    if (tangential_magnitude_squared > cap * cap) {
      tangential_force *= cap / std::sqrt(tangential_magnitude_squared);
      tangential_spring = tangential_force / -tangential_stiffness;
    }
    force += tangential_force;
  }
  return force;
}

// Elastic energy stored in the normal spring at overlap d, J (Hertz: 8/15 E* sqrt(R*) d^(5/2)).
template <scene::ContactLaw kLaw>
inline double normal_elastic_energy(const ContactParameters& parameters, const ContactKinematics& k,
                                    double reference_overlap) {
  if constexpr (kLaw == scene::ContactLaw::hertz_mindlin) {
    return 8.0 / 15.0 * parameters.effective_modulus * std::sqrt(k.effective_radius) * std::pow(k.overlap, 2.5);
  } else {
    const double stiffness =
        core::linear_normal_stiffness(parameters.effective_modulus, k.effective_radius, reference_overlap, k.smaller_radius);
    return 0.5 * stiffness * k.overlap * k.overlap;
  }
}

}  // namespace shearbox::dem
