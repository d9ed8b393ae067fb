// Forward kinematics of a Chain (chain.hpp): the joint frames at q (R_n^0 of eq. 8 and d_n^0 of
// eq. 9, there the product of the DH matrices), the tool pose (T_N^0 of eq. 10) and the tool's
// geometric Jacobian. The other algorithms read the frames forward_kinematics leaves in data.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "chain.hpp"

namespace fuzzyarm {

// Accumulates the joint frames joint by joint: the placement, then Rz(q_i) or Tz(q_i).
template <int N, class S>
inline void forward_kinematics(const Chain<N, S>& chain, const typename Chain<N, S>::Vector& q,
                               ChainData<N, S>& data) noexcept {
  using std::cos;
  using std::sin;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  Matrix3 r = Matrix3::Identity();
  Vector3 o = Vector3::Zero();
  for (int i = 0; i < chain.joint_count(); ++i) {
    const RigidTransform<S>& p = chain.placement[i];
    o += r * p.translation;
    const Matrix3 rp = r * p.rotation;
    if (chain.type[i] == JointType::Revolute) {
      const S c = cos(q[i]), s = sin(q[i]);  // r = rp Rz(q), column by column
      r.col(0) = c * rp.col(0) + s * rp.col(1);
      r.col(1) = c * rp.col(1) - s * rp.col(0);
      r.col(2) = rp.col(2);
    } else {
      r = rp;
      o += rp.col(2) * q[i];
    }
    data.R[i] = r;
    data.o[i] = o;
  }
}

namespace detail {
template <class S>
inline Eigen::Matrix<S, 4, 4> homogeneous(const Eigen::Matrix<S, 3, 3>& r,
                                          const Eigen::Matrix<S, 3, 1>& o) noexcept {
  Eigen::Matrix<S, 4, 4> t = Eigen::Matrix<S, 4, 4>::Identity();
  t.template topLeftCorner<3, 3>() = r;
  t.template topRightCorner<3, 1>() = o;
  return t;
}
}  // namespace detail

// The tool frame in the base frame (after forward_kinematics).
template <int N, class S>
inline Eigen::Matrix<S, 4, 4> tool_pose(const Chain<N, S>& chain, const ChainData<N, S>& data) noexcept {
  const int last = chain.joint_count() - 1;
  return detail::homogeneous<S>(data.R[last] * chain.tool.rotation,
                                data.o[last] + data.R[last] * chain.tool.translation);
}

// The frame link i was described in (chain.link_frame[i]) in the base frame (after
// forward_kinematics): for a DH chain T_{i+1}^0 of eq. 10.
template <int N, class S>
inline Eigen::Matrix<S, 4, 4> link_pose(const Chain<N, S>& chain, const ChainData<N, S>& data,
                                        int i) noexcept {
  const RigidTransform<S>& l = chain.link_frame[i];
  return detail::homogeneous<S>(data.R[i] * l.rotation, data.o[i] + data.R[i] * l.translation);
}

// The geometric Jacobian of the tool frame's origin in the base frame (after forward_kinematics):
// linear velocity in rows 0-2, angular velocity in rows 3-5.
template <int N, class S>
inline CappedMatrix<S, 6, N, 6, joint_capacity<N>> tool_jacobian(const Chain<N, S>& chain,
                                                                 const ChainData<N, S>& data) noexcept {
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  const int n = chain.joint_count();
  CappedMatrix<S, 6, N, 6, joint_capacity<N>> j(6, n);
  const Vector3 pe = data.o[n - 1] + data.R[n - 1] * chain.tool.translation;
  for (int i = 0; i < n; ++i) {
    const Vector3 z = data.R[i].col(2);
    if (chain.type[i] == JointType::Revolute) {
      j.template block<3, 1>(0, i) = z.cross(pe - data.o[i]);
      j.template block<3, 1>(3, i) = z;
    } else {
      j.template block<3, 1>(0, i) = z;
      j.template block<3, 1>(3, i) = Vector3::Zero();
    }
  }
  return j;
}

}  // namespace fuzzyarm
