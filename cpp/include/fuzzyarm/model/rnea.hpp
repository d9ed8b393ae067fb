// Recursive Newton-Euler on a Chain (chain.hpp), written in base coordinates: the joint torques
// that give accelerations qdd at velocities qd, the right-hand side of eq. 1 without friction.
// With base_acc = -gravity it includes G(q) (the usual trick: accelerate the base upwards); with
// base_acc = 0 and qdd = 0 it is B(q)[qd qd] + C(q)[qd^2] of eq. 2.
#pragma once

#include <Eigen/Core>
#include <array>

#include "chain.hpp"

namespace fuzzyarm {

// Reads the frames of forward_kinematics(chain, q, data).
template <int N, class S>
inline typename Chain<N, S>::Vector rnea(const Chain<N, S>& chain, const ChainData<N, S>& data,
                                         const typename Chain<N, S>::Vector& qd,
                                         const typename Chain<N, S>::Vector& qdd,
                                         const typename Chain<N, S>::Vector3& base_acc) noexcept {
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  const int n = chain.joint_count();
  JointArray<Vector3, N> force, moment, com;
  // w, wd: angular velocity and acceleration of link i-1; acc: acceleration of its point at o_prev.
  Vector3 w = Vector3::Zero(), wd = Vector3::Zero(), acc = base_acc, o_prev = Vector3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vector3 z = data.R[i].col(2);
    const Vector3 p = data.o[i] - o_prev;
    acc = acc + wd.cross(p) + w.cross(w.cross(p));  // link i-1's point at o_i
    if (chain.type[i] == JointType::Revolute) {
      wd = wd + z * qdd[i] + w.cross(z * qd[i]);
      w = w + z * qd[i];
    } else {
      acc = acc + S(2) * w.cross(z * qd[i]) + z * qdd[i];  // Coriolis and sliding terms
    }
    o_prev = data.o[i];
    const LinkInertia<S>& l = chain.body[i];
    const Vector3 rc = data.R[i] * l.com;
    const Vector3 acc_c = acc + wd.cross(rc) + w.cross(w.cross(rc));
    const Matrix3 iw = data.R[i] * l.inertia * data.R[i].transpose();
    force[i] = l.mass * acc_c;
    moment[i] = iw * wd + w.cross(iw * w);
    com[i] = data.o[i] + rc;
  }
  typename Chain<N, S>::Vector tau(n);
  // f_next, n_next: on link i+1 from link i, the moment about o_{i+1}.
  Vector3 f_next = Vector3::Zero(), n_next = Vector3::Zero(), o_next = Vector3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Vector3& op = data.o[i];
    const Vector3 fi = force[i] + f_next;
    const Vector3 ni = moment[i] + (com[i] - op).cross(force[i]) + n_next + (o_next - op).cross(f_next);
    const Vector3 z = data.R[i].col(2);
    tau[i] = chain.type[i] == JointType::Revolute ? z.dot(ni) : z.dot(fi);
    o_next = op;
    f_next = fi;
    n_next = ni;
  }
  return tau;
}

}  // namespace fuzzyarm
