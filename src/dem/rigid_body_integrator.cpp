#include "dem/rigid_body_integrator.h"

#include <cmath>
#include <type_traits>

#include "clump/rotation.h"

namespace shearbox::dem {
namespace {

// A batch's rotation state in structure-of-arrays form: lane n is body n. The stages below loop
// over the lanes statement by statement, which the compiler turns into SIMD lanes (two bodies a
// packed instruction with SSE2); in the bodies' own array-of-structures form it could not, and
// one body alone left the core waiting on its rotor's chain of dependent multiplications (a third
// of a settled pour's step, results/bench/profile_2026-12-23.md). Each lane's arithmetic is that
// of a batch of one, operation for operation, and in Eigen's order where Eigen did it before
// (R^T v and R v below).
template <int kCount>
struct RotationLanes {
  double w[kCount], v[3][kCount];  // q = (w, v): body -> space
  double momentum[3][kCount];      // L in the body frame
  double inverse_inertia[3][kCount];
  double rotation[3][3][kCount];  // R(q), [row][column]
};

// The flow of H_k = L_k^2 / (2 I_k) for h turns the body about its axis k by theta = h L_k / I_k:
// q <- q (cos phi/2, sin phi/2 e_k), and the body components of the fixed spatial L turn by -phi
// about e_k. We turn by the Cayley angle phi = 2 atan(theta / 2) = theta - theta^3/12 + ...,
// which needs no trigonometry (sin and cos were a third of a clump step): it is the exact flow
// of a slightly modified H_k(L_k), so each sub-step stays symplectic and keeps L_k, |L| and the
// spatial L exactly (to rounding); the error is O(theta^3), below the splitting's own.
// rotate_about_axis turns every lane about axis kAxis for h.
template <int kAxis, int kCount>
inline void rotate_about_axis(RotationLanes<kCount>& lanes, double h) {
  constexpr int i = (kAxis + 1) % 3;
  constexpr int j = (kAxis + 2) % 3;
  double half_angle[kCount];   // tan(phi / 2)
  double t2[kCount];
  double denominator[kCount];  // 1 / (1 + t^2)
  for (int n = 0; n < kCount; ++n) {
    half_angle[n] = 0.5 * h * lanes.momentum[kAxis][n] * lanes.inverse_inertia[kAxis][n];
    t2[n] = half_angle[n] * half_angle[n];
    // A division would sit on the body's dependency chain, five times a step; for the small
    // turns of a DEM step the series is exact to rounding (its error t^8 < 1e-24).
    denominator[n] = 1.0 - t2[n] * (1.0 - t2[n] * (1.0 - t2[n]));
  }
  for (int n = 0; n < kCount; ++n)  // the rare large turn, apart: the lanes above need no branch
    if (!(t2[n] < 1e-6)) denominator[n] = 1.0 / (1.0 + t2[n]);
  for (int n = 0; n < kCount; ++n) {
    const double c = (1.0 - t2[n]) * denominator[n];        // cos(phi)
    const double s = 2.0 * half_angle[n] * denominator[n];  // sin(phi)
    const double li = lanes.momentum[i][n];
    const double lj = lanes.momentum[j][n];
    lanes.momentum[i][n] = c * li + s * lj;
    lanes.momentum[j][n] = -s * li + c * lj;
    // q <- q (1, tan(phi/2) e_k): the turn times 1/cos(phi/2); kick_and_turn_lanes normalises q
    // at the end. Written out: (w, v) (1, t e_k) = (w - t v_k, v + t w e_k + t v x e_k).
    const double t = half_angle[n];
    const double w = lanes.w[n];
    const double vk = lanes.v[kAxis][n];
    const double vi = lanes.v[i][n];
    const double vj = lanes.v[j][n];
    lanes.w[n] = w - t * vk;
    lanes.v[kAxis][n] = vk + t * w;
    lanes.v[i][n] = vi + t * vj;  // (v x e_k)_i = v_j
    lanes.v[j][n] = vj - t * vi;  // (v x e_k)_j = -v_i
  }
}

// R v for lane n in Eigen's order for a 3 x 3 product (Matrix3d * Vector3d): its first two rows
// are summed (a0 + a1) + a2, as one packed pair, and its last a0 + (a1 + a2).
template <int kCount>
[[gnu::always_inline]] inline Eigen::Vector3d rotated(const double (&r)[3][3][kCount], int n, const double (&v)[3]) {
  return {(r[0][0][n] * v[0] + r[0][1][n] * v[1]) + r[0][2][n] * v[2],
          (r[1][0][n] * v[0] + r[1][1][n] * v[1]) + r[1][2][n] * v[2],
          r[2][0][n] * v[0] + (r[2][1][n] * v[1] + r[2][2][n] * v[2])};
}

// R(q) of every lane, as Eigen's Quaternion::toRotationMatrix forms it.
template <int kCount>
inline void set_rotation_matrices(RotationLanes<kCount>& lanes) {
  for (int n = 0; n < kCount; ++n) {
    const double tx = 2.0 * lanes.v[0][n];
    const double ty = 2.0 * lanes.v[1][n];
    const double tz = 2.0 * lanes.v[2][n];
    const double twx = tx * lanes.w[n];
    const double twy = ty * lanes.w[n];
    const double twz = tz * lanes.w[n];
    const double txx = tx * lanes.v[0][n];
    const double txy = ty * lanes.v[0][n];
    const double txz = tz * lanes.v[0][n];
    const double tyy = ty * lanes.v[1][n];
    const double tyz = tz * lanes.v[1][n];
    const double tzz = tz * lanes.v[2][n];
    lanes.rotation[0][0][n] = 1.0 - (tyy + tzz);
    lanes.rotation[0][1][n] = txy - twz;
    lanes.rotation[0][2][n] = txz + twy;
    lanes.rotation[1][0][n] = txy + twz;
    lanes.rotation[1][1][n] = 1.0 - (txx + tzz);
    lanes.rotation[1][2][n] = tyz - twx;
    lanes.rotation[2][0][n] = txz - twy;
    lanes.rotation[2][1][n] = tyz + twx;
    lanes.rotation[2][2][n] = 1.0 - (txx + tyy);
  }
}

// kick_and_turn_clumps for kCount clumps (1 or kRotationBatch) in lanes. Out of line, as each
// lane function is: inlined into in_batches, the settled pour took 1.5 % longer (measured).
template <int kCount>
[[gnu::noinline]] void kick_and_turn_lanes(const ClumpRotationArrays& clumps, double time_step) {
  RotationLanes<kCount> lanes;
  const double half_step = 0.5 * time_step;
  for (int n = 0; n < kCount; ++n) {
    lanes.w[n] = clumps.orientation[n].w();
    const Eigen::Matrix3d& rotation = clumps.rotation[n];
    const Eigen::Vector3d& torque = clumps.torque[n];
    for (int k = 0; k < 3; ++k) {
      lanes.v[k][n] = clumps.orientation[n].vec()[k];
      lanes.inverse_inertia[k][n] = clumps.inverse_inertia[n][k];
      // L = I w_b + dt/2 R^T T: the first half kick in the body frame, dt/2 R^T T as Eigen forms
      // it, (dt/2 R^T) T.
      const double kick = ((rotation(0, k) * half_step) * torque[0] + (rotation(1, k) * half_step) * torque[1]) +
                          (rotation(2, k) * half_step) * torque[2];
      lanes.momentum[k][n] = clumps.inertia[n][k] * clumps.body_angular_velocity[n][k] + kick;
    }
  }
  rotate_about_axis<0, kCount>(lanes, 0.5 * time_step);
  rotate_about_axis<1, kCount>(lanes, 0.5 * time_step);
  rotate_about_axis<2, kCount>(lanes, time_step);
  rotate_about_axis<1, kCount>(lanes, 0.5 * time_step);
  rotate_about_axis<0, kCount>(lanes, 0.5 * time_step);
  for (int n = 0; n < kCount; ++n) {
    Eigen::Quaterniond& q = clumps.orientation[n];
    q.w() = lanes.w[n];
    for (int k = 0; k < 3; ++k) q.vec()[k] = lanes.v[k][n];
    q.normalize();
    lanes.w[n] = q.w();
    for (int k = 0; k < 3; ++k) lanes.v[k][n] = q.vec()[k];
  }
  set_rotation_matrices(lanes);
  for (int n = 0; n < kCount; ++n) {
    double body_angular_velocity[3];
    for (int k = 0; k < 3; ++k) {
      body_angular_velocity[k] = lanes.inverse_inertia[k][n] * lanes.momentum[k][n];
      clumps.body_angular_velocity[n][k] = body_angular_velocity[k];
      for (int c = 0; c < 3; ++c) clumps.rotation[n](k, c) = lanes.rotation[k][c][n];
    }
    clumps.angular_velocity[n] = rotated(lanes.rotation, n, body_angular_velocity);  // Eq. 12
  }
}
// kick_clumps for kCount clumps in lanes.
template <int kCount>
[[gnu::noinline]] void kick_lanes(const ClumpRotationArrays& clumps, double time_step) {
  double rotation[3][3][kCount];  // [row][column]
  double kick[3][kCount];         // dt/2 I^-1 R^T T
  double body_angular_velocity[3][kCount];
  const double half_step = 0.5 * time_step;
  for (int n = 0; n < kCount; ++n) {
    const Eigen::Vector3d& torque = clumps.torque[n];
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) rotation[k][c][n] = clumps.rotation[n](k, c);
      body_angular_velocity[k][n] = clumps.body_angular_velocity[n][k];
    }
    for (int k = 0; k < 3; ++k) {  // R^T T summed (a0 + a1) + a2, as Eigen does
      const double body_torque =
          (rotation[0][k][n] * torque[0] + rotation[1][k][n] * torque[1]) + rotation[2][k][n] * torque[2];
      kick[k][n] = half_step * (clumps.inverse_inertia[n][k] * body_torque);
    }
  }
  for (int k = 0; k < 3; ++k)
    for (int n = 0; n < kCount; ++n) body_angular_velocity[k][n] += kick[k][n];
  for (int n = 0; n < kCount; ++n) {
    const double lane[3] = {body_angular_velocity[0][n], body_angular_velocity[1][n], body_angular_velocity[2][n]};
    for (int k = 0; k < 3; ++k) clumps.body_angular_velocity[n][k] = lane[k];
    clumps.angular_velocity[n] = rotated(rotation, n, lane);  // Eq. 12
  }
}
// `count` clumps through `lanes`: kRotationBatch at a time, the rest one by one.
template <class Lanes>
void in_batches(const ClumpRotationArrays& clumps, std::int64_t count, Lanes lanes) {
  std::int64_t n = 0;
  for (; n + kRotationBatch <= count; n += kRotationBatch) lanes(clumps.from(n), std::integral_constant<int, kRotationBatch>{});
  for (; n < count; ++n) lanes(clumps.from(n), std::integral_constant<int, 1>{});
}

}  // namespace

void kick_and_turn_clumps(const ClumpRotationArrays& clumps, std::int64_t count, double time_step) {
  in_batches(clumps, count, [&](const ClumpRotationArrays& batch, auto lanes) {
    kick_and_turn_lanes<decltype(lanes)::value>(batch, time_step);
  });
}

void kick_clumps(const ClumpRotationArrays& clumps, std::int64_t count, double time_step) {
  in_batches(clumps, count, [&](const ClumpRotationArrays& batch, auto lanes) {
    kick_lanes<decltype(lanes)::value>(batch, time_step);
  });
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
