// src/clump/rotation: the paper's quaternion formulas (Eqs. 6, 7, 11-13) against Eigen's
// quaternion algebra, an independent path, and against the exact rotation by angle and axis.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clump/clump_template.h"
#include "clump/rotation.h"

namespace shearbox::clump {
namespace {

// Unit quaternions spread over the sphere S^3 (components uniform in [-1, 1], normalised).
std::vector<Eigen::Quaterniond> random_quaternions(int count) {
  Random random(2024);
  std::vector<Eigen::Quaterniond> quaternions;
  while (static_cast<int>(quaternions.size()) < count) {
    const Eigen::Quaterniond q(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1),
                               random.uniform(-1, 1));
    if (q.norm() > 0.1) quaternions.push_back(q.normalized());
  }
  return quaternions;
}

Eigen::Vector3d random_vector(Random& random) {
  return {random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
}

TEST(RotationEq7, EqualsTheTransposeOfEigensRotationMatrix) {
  for (const Eigen::Quaterniond& q : random_quaternions(1000)) {
    const Eigen::Matrix3d difference = space_to_body_matrix(q) - q.toRotationMatrix().transpose();
    EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(RotationEq11And12, MapBetweenFramesAndAreInverse) {
  Random random(5);
  for (const Eigen::Quaterniond& q : random_quaternions(200)) {
    const Eigen::Vector3d vector = random_vector(random);
    // q rotates body -> space (rotation.h): to_space is Eigen's q * v, to_body its inverse.
    EXPECT_LT((to_space(q, vector) - q * vector).norm(), 1e-14);
    EXPECT_LT((to_body(q, vector) - q.conjugate() * vector).norm(), 1e-14);
    EXPECT_LT((to_space(q, to_body(q, vector)) - vector).norm(), 1e-14);
    EXPECT_LT((to_body(q, to_space(q, vector)) - vector).norm(), 1e-14);
  }
}

TEST(RotationEq13, IsHalfTheQuaternionProductWithTheBodyRate) {
  Random random(6);
  for (const Eigen::Quaterniond& q : random_quaternions(200)) {
    const Eigen::Vector3d body_rate = 10.0 * random_vector(random);
    const Eigen::Quaterniond pure(0.0, body_rate.x(), body_rate.y(), body_rate.z());
    const Eigen::Vector4d expected = 0.5 * (q * pure).coeffs();
    EXPECT_LT((quaternion_rate(q, body_rate).coeffs() - expected).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// Integrates dq/dt = quaternion_rate(q, w_b) at constant w_b over `duration`.
Eigen::Quaterniond integrate_rk4(Eigen::Quaterniond q, const Eigen::Vector3d& body_rate, double duration, int steps) {
  const double dt = duration / steps;
  const auto rate = [&](const Eigen::Vector4d& state) {
    return quaternion_rate(Eigen::Quaterniond(state), body_rate).coeffs();
  };
  Eigen::Vector4d state = q.coeffs();
  for (int step = 0; step < steps; ++step) {
    const Eigen::Vector4d k1 = rate(state);
    const Eigen::Vector4d k2 = rate(state + 0.5 * dt * k1);
    const Eigen::Vector4d k3 = rate(state + 0.5 * dt * k2);
    const Eigen::Vector4d k4 = rate(state + dt * k3);
    state += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return Eigen::Quaterniond(state);
}

// The paper's scheme (NOTES.md, "Integration"): explicit Euler on Eq. 13, re-normalised with Eq. 6.
Eigen::Quaterniond integrate_euler(Eigen::Quaterniond q, const Eigen::Vector3d& body_rate, double duration, int steps) {
  const double dt = duration / steps;
  for (int step = 0; step < steps; ++step)
    q = normalized(Eigen::Quaterniond(q.coeffs() + dt * quaternion_rate(q, body_rate).coeffs()));
  return q;
}

// A constant body rate w_b turns the body about its own axis w_b: q(t) = q(0) * R(|w_b| t, w_b).
Eigen::Quaterniond exact_rotation(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_rate, double duration) {
  return q * Eigen::Quaterniond(Eigen::AngleAxisd(body_rate.norm() * duration, body_rate.normalized()));
}

TEST(RotationEq13, IntegratesToTheExactRotationAboutTheBodyAxis) {
  const Eigen::Quaterniond start = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
  const Eigen::Vector3d body_rate(1.2, -2.0, 0.7);  // rad/s, |w| = 2.4
  const double duration = 1.0;                      // s, about 0.4 turn
  const Eigen::Quaterniond exact = exact_rotation(start, body_rate, duration);
  // RK4 with dt = 1 ms: global error ~ (|w| dt)^4 |w| T ~ 1e-10; tolerance 1e-9.
  const Eigen::Quaterniond rk4 = integrate_rk4(start, body_rate, duration, 1000);
  EXPECT_LT((rk4.coeffs() - exact.coeffs()).norm(), 1e-9);
  EXPECT_NEAR(rk4.norm(), 1.0, 1e-9);  // Eq. 13 preserves |q| to the scheme's accuracy
  // Explicit Euler + Eq. 6 at constant w_b: q (1, w_b dt / 2) / |.| is an exact rotation about w_b
  // by 2 atan(|w_b| dt / 2) = |w_b| dt - (|w_b| dt)^3 / 12 + ..., so the error is second order.
  const int steps = 1000;
  const double dt = duration / steps;
  const Eigen::Quaterniond euler = integrate_euler(start, body_rate, duration, steps);
  const double angle = steps * 2.0 * std::atan(0.5 * body_rate.norm() * dt);
  const Eigen::Quaterniond predicted = start * Eigen::Quaterniond(Eigen::AngleAxisd(angle, body_rate.normalized()));
  EXPECT_LT((euler.coeffs() - predicted.coeffs()).norm(), 1e-12);
  const double coarse = (euler.coeffs() - exact.coeffs()).norm();
  const double fine = (integrate_euler(start, body_rate, duration, 2 * steps).coeffs() - exact.coeffs()).norm();
  EXPECT_LT(coarse, 1e-5);
  EXPECT_NEAR(coarse / fine, 4.0, 0.1);
}

TEST(RotationEq6, NormalizedIsUnitAndKeepsTheDirection) {
  Random random(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond q(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-3, 3),
                               random.uniform(-3, 3));
    const Eigen::Quaterniond unit = normalized(q);
    EXPECT_NEAR(unit.norm(), 1.0, 1e-15);
    EXPECT_LT((unit.coeffs() - q.normalized().coeffs()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

}  // namespace
}  // namespace shearbox::clump
