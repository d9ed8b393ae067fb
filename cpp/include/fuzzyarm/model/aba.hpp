// Forward dynamics of a Chain (chain.hpp) by Featherstone's articulated-body algorithm
// ("Rigid Body Dynamics Algorithms", Springer 2008, ch. 7), written in base coordinates: every
// spatial vector is (angular; linear) at the base origin, so no transform between links is
// needed (Pinocchio's world-frame variant does the same). qdd = M(q)^-1 (tau - N(q, qd)) of
// eq. 3, friction included, in O(N), without forming M.
//
// For the chains we ship (N <= 7) LDLT of CRBA (forward_dynamics.hpp) is faster; Arm uses that.
// bench/peer_pinocchio.cpp times both beside Pinocchio's ABA.
#pragma once

#include <Eigen/Core>
#include <array>

#include "chain.hpp"
#include "crba.hpp"  // detail::point_inertia

namespace fuzzyarm {

namespace detail {
template <class S>
using Motion6 = Eigen::Matrix<S, 6, 1>;

// m x n for motion vectors: (w x n_w; w x n_v + v x n_w).
template <class S>
inline Motion6<S> motion_cross(const Motion6<S>& m, const Motion6<S>& n) noexcept {
  Motion6<S> r;
  const auto w = m.template head<3>(), v = m.template tail<3>();
  r.template head<3>() = w.cross(n.template head<3>());
  r.template tail<3>() = w.cross(n.template tail<3>()) + v.cross(n.template head<3>());
  return r;
}

// m x* f for a force f = (moment about the origin; force): (w x f_n + v x f_f; w x f_f).
template <class S>
inline Motion6<S> force_cross(const Motion6<S>& m, const Motion6<S>& f) noexcept {
  Motion6<S> r;
  const auto w = m.template head<3>(), v = m.template tail<3>();
  r.template head<3>() = w.cross(f.template head<3>()) + v.cross(f.template tail<3>());
  r.template tail<3>() = w.cross(f.template tail<3>());
  return r;
}

template <class S>
inline Eigen::Matrix<S, 3, 3> skew(const Eigen::Matrix<S, 3, 1>& v) noexcept {
  Eigen::Matrix<S, 3, 3> k;
  k << S(0), -v[2], v[1], v[2], S(0), -v[0], -v[1], v[0], S(0);
  return k;
}
}  // namespace detail

// Reads the frames of forward_kinematics(chain, q, data). Its scratch (per joint: the motion
// subspace s, bias acceleration c, articulated inertia IA and bias force pA, U = IA s, D = s^T U,
// u = tau - F(qd) - s^T pA) is on the stack: 62 scalars per joint of capacity.
template <int N, class S>
inline typename Chain<N, S>::Vector aba(const Chain<N, S>& chain, const ChainData<N, S>& data,
                                        const typename Chain<N, S>::Vector& qd,
                                        const typename Chain<N, S>::Vector& tau) noexcept {
  using Vector3 = Eigen::Matrix<S, 3, 1>;
  using Matrix3 = Eigen::Matrix<S, 3, 3>;
  using Motion = detail::Motion6<S>;
  struct Scratch {
    JointArray<Motion, N> s, c, pA, U;
    JointArray<Eigen::Matrix<S, 6, 6>, N> IA;
    JointArray<S, N> D, u;
  } w;
  const int n = chain.joint_count();
  // Pass 1, base to tip: velocities, bias accelerations c = v x (s qd) (s is fixed in the parent,
  // so its rate is v x s), and each body's spatial inertia about the base origin with its bias
  // force v x* (I v).
  Motion v = Motion::Zero();
  for (int i = 0; i < n; ++i) {
    const Vector3 z = data.R[i].col(2);
    Motion& s = w.s[i];
    // Assigned by halves: a comma initializer of two float 3-vectors trips GCC 12's -Warray-bounds.
    if (chain.type[i] == JointType::Revolute) {
      s.template head<3>() = z;
      s.template tail<3>() = data.o[i].cross(z);
    } else {
      s.template head<3>().setZero();
      s.template tail<3>() = z;
    }
    const Motion vj = s * qd[i];
    v += vj;
    w.c[i] = detail::motion_cross<S>(v, vj);
    const LinkInertia<S>& l = chain.body[i];
    const Vector3 com = data.o[i] + data.R[i] * l.com;
    const Matrix3 mcx = l.mass * detail::skew<S>(com);
    auto& ia = w.IA[i];
    ia.template topLeftCorner<3, 3>() =
        data.R[i] * l.inertia * data.R[i].transpose() + l.mass * detail::point_inertia<S>(com);
    ia.template topRightCorner<3, 3>() = mcx;
    ia.template bottomLeftCorner<3, 3>() = -mcx;
    ia.template bottomRightCorner<3, 3>() = l.mass * Matrix3::Identity();
    w.pA[i] = detail::force_cross<S>(v, Motion(ia * v));
  }
  // Pass 2, tip to base: articulated inertias and bias forces, each handed to its parent.
  for (int i = n - 1; i >= 0; --i) {
    w.U[i] = w.IA[i] * w.s[i];
    w.D[i] = w.s[i].dot(w.U[i]);
    w.u[i] = tau[i] - friction_torque(chain.friction[i], qd[i]) - w.s[i].dot(w.pA[i]);
    if (i > 0) {
      const auto ia = (w.IA[i] - w.U[i] * w.U[i].transpose() / w.D[i]).eval();
      w.pA[i - 1] += w.pA[i] + ia * w.c[i] + w.U[i] * (w.u[i] / w.D[i]);
      w.IA[i - 1] += ia;
    }
  }
  // Pass 3, base to tip: accelerations, the base accelerating against gravity.
  Motion a;
  a.template head<3>().setZero();
  a.template tail<3>() = -chain.gravity;
  typename Chain<N, S>::Vector qdd(n);
  for (int i = 0; i < n; ++i) {
    a += w.c[i];
    qdd[i] = (w.u[i] - w.U[i].dot(a)) / w.D[i];
    a += w.s[i] * qdd[i];
  }
  return qdd;
}

}  // namespace fuzzyarm
