// Rotation of a rigid body over one step: the two schemes behind numerics.dem.rotation_scheme.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace shearbox::dem {

// Splitting (default): the free rotor H = sum_k L_k^2 / (2 I_k) split into its three terms, each
// a rotation about one principal axis, composed symmetrically (x/2, y/2, z, y/2, x/2):
// Dullweber, Leimkuhler and McLachlan (1997), with Cayley rotations (rigid_body_integrator.cpp).
// Symplectic and time-reversible; |L| and the space-frame L are conserved to rounding, energy
// errors stay bounded.
//
// The drift's rotation of `count` clumps, the arrays pointing at the first: the first half kick
// of the body-frame momentum, L = I w_b + dt/2 R^T T, the free rotor over dt, then w_b = I^-1 L,
// R = R(q) and the space-frame w = R w_b (Eq. 12). `orientation` (body -> space), `rotation`,
// `body_angular_velocity` and `angular_velocity` are updated; `torque` is the space-frame torque.
// The clumps go kRotationBatch at a time in SIMD lanes, the rest one by one; each body's result
// is bit for bit the same either way.
inline constexpr int kRotationBatch = 8;
struct ClumpRotationArrays {
  Eigen::Quaterniond* orientation;
  Eigen::Matrix3d* rotation;
  Eigen::Vector3d* body_angular_velocity;  // rad/s
  Eigen::Vector3d* angular_velocity;       // rad/s, space frame
  const Eigen::Vector3d* torque;           // N m, space frame
  const Eigen::Vector3d* inertia;          // kg m^2, principal
  const Eigen::Vector3d* inverse_inertia;  // 1/(kg m^2)
  // The same arrays from the n-th clump on.
  ClumpRotationArrays from(std::int64_t n) const {
    return {orientation + n, rotation + n, body_angular_velocity + n, angular_velocity + n,
            torque + n,      inertia + n,  inverse_inertia + n};
  }
};
void kick_and_turn_clumps(const ClumpRotationArrays& clumps, std::int64_t count, double time_step);

// The splitting's second half kick of `count` clumps, in lanes as above: w_b += dt/2 I^-1 R^T T
// (L += dt/2 R^T T), then w = R w_b (Eq. 12). Reads `rotation`, `torque` and `inverse_inertia`,
// updates `body_angular_velocity` and `angular_velocity`.
void kick_clumps(const ClumpRotationArrays& clumps, std::int64_t count, double time_step);

// The paper's explicit scheme: Euler's equations (Eqs. 8-10, Eq. 8 corrected in NOTES.md) for the
// body angular velocity with the body torque of Eq. 11, the quaternion rate of Eq. 13, both by
// explicit Euler from the values at the start of the step, then Eq. 6's normalisation.
void paper_euler_rotation(Eigen::Quaterniond& q, Eigen::Vector3d& body_angular_velocity,
                          const Eigen::Vector3d& inertia, const Eigen::Vector3d& space_torque, double time_step);

// Rotation kinetic energy 1/2 sum I_k w_k^2 and space-frame angular momentum, for checks.
double rotational_energy(const Eigen::Vector3d& body_angular_velocity, const Eigen::Vector3d& inertia);
Eigen::Vector3d space_angular_momentum(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_angular_velocity,
                                       const Eigen::Vector3d& inertia);

}  // namespace shearbox::dem
