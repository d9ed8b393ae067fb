// Standard Denavit-Hartenberg link description and the per-link transform of eqs. 5-10.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace fuzzyarm {

enum class JointType { Revolute, Prismatic };

// One row of a standard (distal) DH table. Frame i sits at the far end of link i; joint i moves
// about / along z_{i-1}. The joint variable q_i adds to theta (revolute) or to d (prismatic):
//   revolute:  theta_i = q_i + theta_offset, d_i = d
//   prismatic: theta_i = theta_offset,       d_i = d + q_i
template <class S = double>
struct DHParameters {
  S theta_offset = S(0);
  S d = S(0);
  S a = S(0);
  S alpha = S(0);
  JointType type = JointType::Revolute;
};

// theta_i and d_i of a DH row at joint value q.
template <class S>
inline void dh_joint_values(const DHParameters<S>& p, S q, S& theta, S& d) noexcept {
  if (p.type == JointType::Revolute) {
    theta = q + p.theta_offset;
    d = p.d;
  } else {
    theta = p.theta_offset;
    d = p.d + q;
  }
}

// R_i^{i-1} = U(theta) V(alpha) (eq. 5): U, a rotation theta about z (eq. 6), then V, a rotation
// alpha about x (eq. 7).
template <class S>
inline Eigen::Matrix<S, 3, 3> dh_rotation(S theta, S alpha) noexcept {
  using std::cos;
  using std::sin;
  const S ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  Eigen::Matrix<S, 3, 3> r;
  r << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, S(0), sa, ca;
  return r;
}

// U(theta) S with S = (a, 0, d): the origin of frame i in frame i-1 (one term of eq. 9).
template <class S>
inline Eigen::Matrix<S, 3, 1> dh_displacement(S theta, S a, S d) noexcept {
  using std::cos;
  using std::sin;
  return Eigen::Matrix<S, 3, 1>(a * cos(theta), a * sin(theta), d);
}

// The homogeneous transform T_i^{i-1} of one link at joint value q (one factor of eq. 10).
template <class S>
inline Eigen::Matrix<S, 4, 4> dh_transform(const DHParameters<S>& p, S q) noexcept {
  S theta, d;
  dh_joint_values(p, q, theta, d);
  Eigen::Matrix<S, 4, 4> t = Eigen::Matrix<S, 4, 4>::Identity();
  t.template topLeftCorner<3, 3>() = dh_rotation(theta, p.alpha);
  t.template topRightCorner<3, 1>() = dh_displacement(theta, p.a, d);
  return t;
}

}  // namespace fuzzyarm
