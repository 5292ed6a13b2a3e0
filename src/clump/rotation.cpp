// The paper's quaternion relations, written from its formulas (not from Eigen's), so that the
// tests can compare them with Eigen as an independent path.
#include "clump/rotation.h"

#include <cmath>

namespace shearbox::clump {

Eigen::Matrix3d space_to_body_matrix(const Eigen::Quaterniond& q) {
  const double q0 = q.w();
  const double q1 = q.x();
  const double q2 = q.y();
  const double q3 = q.z();
  Eigen::Matrix3d space_to_body;
  // Eq. 7 of the paper, row by row.
  space_to_body << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2.0 * (q1 * q2 + q0 * q3), 2.0 * (q1 * q3 - q0 * q2),
      2.0 * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2.0 * (q2 * q3 + q0 * q1),
      2.0 * (q1 * q3 + q0 * q2), 2.0 * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
  return space_to_body;
}

Eigen::Vector3d to_body(const Eigen::Quaterniond& q, const Eigen::Vector3d& space_vector) {
  return space_to_body_matrix(q) * space_vector;  // Eq. 11
}

Eigen::Vector3d to_space(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_vector) {
  return space_to_body_matrix(q).transpose() * body_vector;  // Eq. 12
}

Eigen::Quaterniond quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_angular_velocity) {
  const double q0 = q.w();
  const double q1 = q.x();
  const double q2 = q.y();
  const double q3 = q.z();
  Eigen::Matrix4d w_matrix;  // W of Eq. 13
  w_matrix << q0, -q1, -q2, -q3,  //
      q1, q0, -q3, q2,            //
      q2, q3, q0, -q1,            //
      q3, -q2, q1, q0;
  const Eigen::Vector4d pure_body_rate(0.0, body_angular_velocity.x(), body_angular_velocity.y(),
                                       body_angular_velocity.z());
  const Eigen::Vector4d rate = 0.5 * w_matrix * pure_body_rate;  // Eq. 13, (q0', q1', q2', q3')
  return Eigen::Quaterniond(rate(0), rate(1), rate(2), rate(3));
}

Eigen::Quaterniond normalized(const Eigen::Quaterniond& q) {
  // Eq. 6: restore q0^2 + q1^2 + q2^2 + q3^2 = 1 after an integration step.
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  return Eigen::Quaterniond(q.w() / norm, q.x() / norm, q.y() / norm, q.z() / norm);
}

}  // namespace shearbox::clump
