// Rotation of a rigid body over one step: the two schemes behind numerics.dem.rotation_scheme.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shearbox::dem {

// Splitting (default): the free rotor H = sum_k L_k^2 / (2 I_k) split into its three terms, each
// a rotation about one principal axis, composed symmetrically (x/2, y/2, z, y/2, x/2):
// Dullweber, Leimkuhler and McLachlan (1997), with Cayley rotations (rigid_body_integrator.cpp).
// Symplectic and time-reversible; |L| and the space-frame L are conserved to rounding, energy
// errors stay bounded. It turns kCount bodies at once (1 or kRotationBatch): q[n] body -> space, body_momentum[n] L in
// the body frame (both updated), inverse_inertia[n] the inverse principal moments. Each body's result is bit for bit
// that of a batch of one, but the bodies' chains of dependent operations are interleaved, so the core overlaps them
// (the engine's drift turns kRotationBatch at a time).
inline constexpr int kRotationBatch = 8;
template <int kCount>
void rotate_free_bodies(Eigen::Quaterniond* q, Eigen::Vector3d* body_momentum, const Eigen::Vector3d* inverse_inertia,
                        double time_step);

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
