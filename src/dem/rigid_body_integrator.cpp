#include "dem/rigid_body_integrator.h"

#include <cmath>

#include "clump/rotation.h"

namespace shearbox::dem {
namespace {

// The flow of H_k = L_k^2 / (2 I_k) for h turns the body about its axis k by theta = h L_k / I_k:
// q <- q (cos phi/2, sin phi/2 e_k), and the body components of the fixed spatial L turn by -phi
// about e_k. We turn by the Cayley angle phi = 2 atan(theta / 2) = theta - theta^3/12 + ...,
// which needs no trigonometry (sin and cos were a third of a clump step): it is the exact flow
// of a slightly modified H_k(L_k), so each sub-step stays symplectic and keeps L_k, |L| and the
// spatial L exactly (to rounding); the error is O(theta^3), below the splitting's own.
//
// The turn about axis kAxis of `kCount` bodies, each statement done for the whole batch before
// the next: a body's five sub-steps are one chain of dependent multiplications, and one body
// alone left the core waiting on it (a third of a settled pour's step before the batch,
// results/bench/profile_2026-12-23.md); across a batch the chains overlap. Each body's
// arithmetic is that of a batch of one.
template <int kAxis, int kCount>
inline void rotate_about_axis(Eigen::Quaterniond* q, Eigen::Vector3d* momentum, const Eigen::Vector3d* inverse_inertia,
                              double h) {
  constexpr int i = (kAxis + 1) % 3;
  constexpr int j = (kAxis + 2) % 3;
  for (int n = 0; n < kCount; ++n) {
    const double half_angle = 0.5 * h * momentum[n][kAxis] * inverse_inertia[n][kAxis];  // tan(phi / 2)
    // 1 / (1 + t^2): a division would sit on the body's dependency chain, five times a step; for
    // the small turns of a DEM step the series is exact to rounding (its error t^8 < 1e-24).
    const double t2 = half_angle * half_angle;
    const double denominator = t2 < 1e-6 ? 1.0 - t2 * (1.0 - t2 * (1.0 - t2)) : 1.0 / (1.0 + t2);
    const double c = (1.0 - t2) * denominator;        // cos(phi)
    const double s = 2.0 * half_angle * denominator;  // sin(phi)
    const double li = momentum[n][i];
    const double lj = momentum[n][j];
    momentum[n][i] = c * li + s * lj;
    momentum[n][j] = -s * li + c * lj;
    // q <- q (1, tan(phi/2) e_k): the turn times 1/cos(phi/2); rotate_free_bodies normalises q
    // at the end. Written out: (w, v) (1, t e_k) = (w - t v_k, v + t w e_k + t v x e_k).
    const double t = half_angle;
    const double w = q[n].w();
    const Eigen::Vector3d v = q[n].vec();
    q[n].w() = w - t * v[kAxis];
    q[n].vec()[kAxis] = v[kAxis] + t * w;
    q[n].vec()[i] = v[i] + t * v[j];  // (v x e_k)_i = v_j
    q[n].vec()[j] = v[j] - t * v[i];  // (v x e_k)_j = -v_i
  }
}

}  // namespace

template <int kCount>
void rotate_free_bodies(Eigen::Quaterniond* q, Eigen::Vector3d* body_momentum, const Eigen::Vector3d* inverse_inertia,
                        double time_step) {
  rotate_about_axis<0, kCount>(q, body_momentum, inverse_inertia, 0.5 * time_step);
  rotate_about_axis<1, kCount>(q, body_momentum, inverse_inertia, 0.5 * time_step);
  rotate_about_axis<2, kCount>(q, body_momentum, inverse_inertia, time_step);
  rotate_about_axis<1, kCount>(q, body_momentum, inverse_inertia, 0.5 * time_step);
  rotate_about_axis<0, kCount>(q, body_momentum, inverse_inertia, 0.5 * time_step);
  for (int n = 0; n < kCount; ++n) q[n].normalize();
}
template void rotate_free_bodies<1>(Eigen::Quaterniond*, Eigen::Vector3d*, const Eigen::Vector3d*, double);
template void rotate_free_bodies<kRotationBatch>(Eigen::Quaterniond*, Eigen::Vector3d*, const Eigen::Vector3d*, double);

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
