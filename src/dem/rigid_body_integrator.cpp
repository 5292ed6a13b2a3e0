#include "dem/rigid_body_integrator.h"

#include <cmath>

#include "clump/rotation.h"

namespace shearbox::dem {
namespace {

// Exact flow of H_k = L_k^2 / (2 I_k) for h: the body turns about its axis k by theta = h L_k / I_k,
// so q <- q (cos theta/2, sin theta/2 e_k) and the body components of the fixed spatial L turn by
// -theta about e_k.
void rotate_about_axis(Eigen::Quaterniond& q, Eigen::Vector3d& momentum, const Eigen::Vector3d& inertia,
                       int axis, double h) {
  const double angle = h * momentum[axis] / inertia[axis];
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double li = momentum[i];
  const double lj = momentum[j];
  momentum[i] = c * li + s * lj;
  momentum[j] = -s * li + c * lj;
  Eigen::Quaterniond turn(std::cos(0.5 * angle), 0.0, 0.0, 0.0);
  turn.vec()[axis] = std::sin(0.5 * angle);
  q = q * turn;
}

}  // namespace

void rotate_free_body(Eigen::Quaterniond& q, Eigen::Vector3d& body_momentum, const Eigen::Vector3d& inertia,
                      double time_step) {
  rotate_about_axis(q, body_momentum, inertia, 0, 0.5 * time_step);
  rotate_about_axis(q, body_momentum, inertia, 1, 0.5 * time_step);
  rotate_about_axis(q, body_momentum, inertia, 2, time_step);
  rotate_about_axis(q, body_momentum, inertia, 1, 0.5 * time_step);
  rotate_about_axis(q, body_momentum, inertia, 0, 0.5 * time_step);
  q.normalize();
}

void paper_euler_rotation(Eigen::Quaterniond& q, Eigen::Vector3d& body_angular_velocity,
                          const Eigen::Vector3d& inertia, const Eigen::Vector3d& space_torque, double time_step) {
  const Eigen::Vector3d& w = body_angular_velocity;
  const Eigen::Vector3d body_torque = clump::to_body(q, space_torque);  // Eq. 11
  const Eigen::Vector3d acceleration(  // Eqs. 8-10
      body_torque.x() / inertia.x() + (inertia.y() - inertia.z()) / inertia.x() * w.y() * w.z(),
      body_torque.y() / inertia.y() + (inertia.z() - inertia.x()) / inertia.y() * w.z() * w.x(),
      body_torque.z() / inertia.z() + (inertia.x() - inertia.y()) / inertia.z() * w.x() * w.y());
  const Eigen::Quaterniond rate = clump::quaternion_rate(q, w);  // Eq. 13
  q = clump::normalized(Eigen::Quaterniond(q.coeffs() + time_step * rate.coeffs()));  // Eq. 6
  body_angular_velocity += time_step * acceleration;
}

double rotational_energy(const Eigen::Vector3d& body_angular_velocity, const Eigen::Vector3d& inertia) {
  return 0.5 * body_angular_velocity.cwiseProduct(body_angular_velocity).dot(inertia);
}

Eigen::Vector3d space_angular_momentum(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_angular_velocity,
                                       const Eigen::Vector3d& inertia) {
  return q * inertia.cwiseProduct(body_angular_velocity);
}

}  // namespace shearbox::dem
