// Rotations in one place: the paper's quaternion relations (Eqs. 6, 7, 11-13).
//
// Convention: a unit quaternion q = (q0, q1, q2, q3) = (w, x, y, z) rotates body-frame vectors
// into the space frame, R(q) = Eigen::Quaterniond(w, x, y, z).toRotationMatrix(), v_s = R v_b.
// The paper's matrix A (Eq. 7) maps the other way, space -> body: e_b = A e_s, A = R^T.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shearbox::clump {

// Eq. 7: A(q), space -> body.
Eigen::Matrix3d space_to_body_matrix(const Eigen::Quaterniond& q);
// Eq. 11: M_b = A M_s.
Eigen::Vector3d to_body(const Eigen::Quaterniond& q, const Eigen::Vector3d& space_vector);
// Eq. 12: w_s = A^T w_b.
Eigen::Vector3d to_space(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_vector);
// Eq. 13: dq/dt = 1/2 W(q) (0, w_b), returned as (w, x, y, z) coefficients in a quaternion.
Eigen::Quaterniond quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& body_angular_velocity);
// Eq. 6: q / |q|.
Eigen::Quaterniond normalized(const Eigen::Quaterniond& q);

}  // namespace shearbox::clump
